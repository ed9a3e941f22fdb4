#include "spectral_pairs.h"
#include "mirror_index.h"

#include <pcl_terrain/texton/fft_correlation.h>

#include <stdexcept>

namespace pcl_terrain::texton {
namespace {

using detail::reflect;

}  // namespace

void SpectralPairs::forward(const float* re, const float* im, int rows, int cols, float* tmp_re,
                            float* tmp_im, float* out_re, float* out_im,
                            TextonKernel kernel) const {
  // Along y for each of the `cols` used columns (lanes = columns, contiguous reads), written
  // transposed as tmp[x][ky]; columns >= cols are zero and stay implicit.
  BatchFftIo a = BatchFftIo::reading(cols, re, im, 1, cols, rows);
  a.writing(tmp_re, tmp_im, ny_, 1, 0, ny_);
  batchFft(plan_y_, false, a, kernel);
  // Along x for each ky (lanes = ky, contiguous), into out[ky / 8][kx][ky % 8].
  BatchFftIo b = BatchFftIo::reading(ny_, tmp_re, tmp_im, 1, ny_, cols);
  b.writing(out_re, out_im, 1, kBlock, 0, nx_);
  b.out_block = kBlock;
  b.out_block_stride = static_cast<std::ptrdiff_t>(kBlock) * nx_;
  batchFft(plan_x_, false, b, kernel);
}

SpectralPairs::SpectralPairs(int width, int height, int radius, const std::vector<Pair>& pairs)
    : width_(width),
      height_(height),
      radius_(radius),
      nx_(FftCorrelator::fastSize(width + 2 * radius)),
      ny_(FftCorrelator::fastSize(height + 2 * radius)),
      plan_x_(nx_),
      plan_y_(ny_) {
  const std::size_t n = static_cast<std::size_t>(nx_) * ny_;
  const float scale = 1.0f / static_cast<float>(n);
  std::vector<float> q_re(n), q_im(n), t_re(n), t_im(n);
  const std::size_t spectrum = spectrumSize();
  for (const auto& [a, b] : pairs) {
    for (const Kernel* k : {a, b})
      if (k && (k->width > 2 * radius_ + 1 || k->height > 2 * radius_ + 1))
        throw std::invalid_argument("SpectralPairs: kernel larger than the prepared radius");
    // Flipped kernels (correlation = convolution with the flip), a real and b imaginary, on the
    // full ny x nx grid (the flip wraps around).
    std::fill(q_re.begin(), q_re.end(), 0.0f);
    std::fill(q_im.begin(), q_im.end(), 0.0f);
    auto place = [&](const Kernel& k, std::vector<float>& q) {
      const int rx = k.width / 2, ry = k.height / 2;
      for (int dy = -ry; dy <= ry; ++dy)
        for (int dx = -rx; dx <= rx; ++dx) {
          const int x = (-dx + nx_) % nx_, y = (-dy + ny_) % ny_;
          q[static_cast<std::size_t>(y) * nx_ + x] += k.at(dx, dy) * scale;
        }
    };
    place(*a, q_re);
    if (b) place(*b, q_im);
    std::vector<float> s_re(spectrum), s_im(spectrum);
    forward(q_re.data(), q_im.data(), ny_, nx_, t_re.data(), t_im.data(), s_re.data(), s_im.data(),
            TextonKernel::Auto);
    spectra_re_.push_back(std::move(s_re));
    spectra_im_.push_back(std::move(s_im));
    has_b_.push_back(b != nullptr);
  }
}

void SpectralPairs::apply(const GrayImage& image, const Sink& sink, TextonKernel kernel) const {
  if (image.width != width_ || image.height != height_)
    throw std::invalid_argument("SpectralPairs: image size differs from the prepared one");
  const std::size_t n = static_cast<std::size_t>(nx_) * ny_;
  const int pw = width_ + 2 * radius_, ph = height_ + 2 * radius_;
  // Scratch kept per thread (about 8 MB at 576 x 576) instead of being allocated, page-faulted and
  // zeroed for every image.
  thread_local std::vector<float> padded, t_re, t_im, s_re, s_im, p_re, p_im, out_a, out_b;
  padded.resize(static_cast<std::size_t>(pw) * ph);
  t_re.resize(n);
  t_im.resize(n);
  s_re.resize(spectrumSize());
  s_im.resize(spectrumSize());
  // Mirrored padding of exactly radius; zeros beyond are implicit (they never reach an output
  // pixel).
  std::vector<int> xs(pw);
  for (int x = 0; x < pw; ++x) xs[x] = reflect(x - radius_, width_);
  for (int y = 0; y < ph; ++y) {
    const float* src =
        image.data.data() + static_cast<std::size_t>(reflect(y - radius_, height_)) * width_;
    float* dst = padded.data() + static_cast<std::size_t>(y) * pw;
    for (int x = 0; x < pw; ++x) dst[x] = src[xs[x]];
  }
  forward(padded.data(), nullptr, ph, pw, t_re.data(), t_im.data(), s_re.data(), s_im.data(),
          kernel);

  const std::size_t mid = static_cast<std::size_t>(ny_) * width_,
                    out_n = static_cast<std::size_t>(width_) * height_;
  p_re.resize(mid);
  p_im.resize(mid);
  out_a.resize(out_n);
  out_b.resize(out_n);
  for (std::size_t i = 0; i < spectra_re_.size(); ++i) {
    // Inverse along kx for every ky (lanes = ky), the product with the kernel spectrum taken as it
    // is read; keep only the output columns x in [radius, radius + width), as p[ky][x - radius].
    BatchFftIo a = BatchFftIo::reading(ny_, s_re.data(), s_im.data(), 1, kBlock, nx_);
    a.in_block = kBlock;
    a.in_block_stride = static_cast<std::ptrdiff_t>(kBlock) * nx_;
    a.mul_re = spectra_re_[i].data();
    a.mul_im = spectra_im_[i].data();
    a.writing(p_re.data(), p_im.data(), width_, 1, radius_, width_);
    batchFft(plan_x_, true, a, kernel);
    // Inverse along ky for the output columns only (lanes = x), writing the output rows straight
    // into the two images: real part = kernel a, imaginary part = kernel b.
    BatchFftIo b = BatchFftIo::reading(width_, p_re.data(), p_im.data(), 1, width_, ny_);
    b.writing(out_a.data(), has_b_[i] ? out_b.data() : nullptr, 1, width_, radius_, height_);
    batchFft(plan_y_, true, b, kernel);
    sink(i, out_a.data(), has_b_[i] ? out_b.data() : nullptr);
  }
}

}  // namespace pcl_terrain::texton
