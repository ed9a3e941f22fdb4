#include "spectral_pairs.h"

#include <pcl_terrain/texton/fft_correlation.h>

#include <unsupported/Eigen/FFT>

#include <algorithm>
#include <stdexcept>

namespace pcl_terrain::texton {
namespace {

using Cf = std::complex<float>;

int reflect(int i, int n) {
  if (n == 1) return 0;
  while (i < 0 || i >= n) i = (i < 0) ? -i : 2 * n - 2 - i;
  return i;
}

// dst (cols x rows) = transpose of the first `rows` rows of src (rows x cols), in cache-sized tiles.
void transpose(const Cf* src, int rows, int cols, int src_stride, Cf* dst, int dst_stride) {
  constexpr int kTile = 16;
  for (int r0 = 0; r0 < rows; r0 += kTile)
    for (int c0 = 0; c0 < cols; c0 += kTile) {
      const int r1 = std::min(rows, r0 + kTile), c1 = std::min(cols, c0 + kTile);
      for (int r = r0; r < r1; ++r)
        for (int c = c0; c < c1; ++c) dst[static_cast<std::size_t>(c) * dst_stride + r] = src[static_cast<std::size_t>(r) * src_stride + c];
    }
}

// Eigen's FFT object caches twiddles per length; unscaled so that the 1 / n goes into the spectra.
Eigen::FFT<float> makeFft() {
  Eigen::FFT<float> fft;
  fft.SetFlag(Eigen::FFT<float>::Unscaled);
  return fft;
}

}  // namespace

void SpectralPairs::forward(std::vector<Cf>& grid, int used_rows, std::vector<Cf>& buf) const {
  Eigen::FFT<float> fft = makeFft();
  // Rows: only the used ones (the transform of a zero row is zero).
  std::fill(buf.begin() + static_cast<std::size_t>(used_rows) * nx_, buf.end(), Cf(0.0f, 0.0f));
  for (int y = 0; y < used_rows; ++y)
    fft.fwd(buf.data() + static_cast<std::size_t>(y) * nx_, grid.data() + static_cast<std::size_t>(y) * nx_, nx_);
  transpose(buf.data(), ny_, nx_, nx_, grid.data(), ny_);
  // Columns, now contiguous rows of the transposed grid.
  for (int x = 0; x < nx_; ++x)
    fft.fwd(buf.data() + static_cast<std::size_t>(x) * ny_, grid.data() + static_cast<std::size_t>(x) * ny_, ny_);
  grid.swap(buf);
}

SpectralPairs::SpectralPairs(int width, int height, int radius, const std::vector<Pair>& pairs)
    : width_(width), height_(height), radius_(radius) {
  nx_ = FftCorrelator::fastSize(width_ + 2 * radius_);
  ny_ = FftCorrelator::fastSize(height_ + 2 * radius_);
  const std::size_t n = static_cast<std::size_t>(nx_) * ny_;
  const float scale = 1.0f / static_cast<float>(n);
  std::vector<Cf> buf(n);
  for (const auto& [a, b] : pairs) {
    for (const Kernel* k : {a, b})
      if (k && (k->width > 2 * radius_ + 1 || k->height > 2 * radius_ + 1))
        throw std::invalid_argument("SpectralPairs: kernel larger than the prepared radius");
    // Flipped kernels (correlation = convolution with the flip), a real and b imaginary.
    std::vector<Cf> q(n, Cf(0.0f, 0.0f));
    auto place = [&](const Kernel& k, bool imag) {
      const int rx = k.width / 2, ry = k.height / 2;
      for (int dy = -ry; dy <= ry; ++dy)
        for (int dx = -rx; dx <= rx; ++dx) {
          const int x = (-dx + nx_) % nx_, y = (-dy + ny_) % ny_;
          const float v = k.at(dx, dy) * scale;
          q[static_cast<std::size_t>(y) * nx_ + x] += imag ? Cf(0.0f, v) : Cf(v, 0.0f);
        }
    };
    place(*a, false);
    if (b) place(*b, true);
    forward(q, ny_, buf);
    spectra_.push_back(std::move(q));
    has_b_.push_back(b != nullptr);
  }
}

void SpectralPairs::apply(const GrayImage& image, const Sink& sink) const {
  if (image.width != width_ || image.height != height_)
    throw std::invalid_argument("SpectralPairs: image size differs from the prepared one");
  const std::size_t n = static_cast<std::size_t>(nx_) * ny_;
  const int pw = width_ + 2 * radius_, ph = height_ + 2 * radius_;
  // Scratch kept per thread: three transforms' worth (7.6 MB at 576 x 576) that would otherwise
  // be allocated, page-faulted and zeroed for every image (measured: about a tenth of the time).
  thread_local std::vector<Cf> s, buf, q;
  thread_local std::vector<float> out_a, out_b;
  s.resize(n);
  buf.resize(n);
  q.resize(n);
  // Mirrored padding of exactly radius, zeros beyond (never reach an output pixel).
  std::vector<int> xs(pw);
  for (int x = 0; x < pw; ++x) xs[x] = reflect(x - radius_, width_);
  for (int y = 0; y < ph; ++y) {
    const float* src = image.data.data() + static_cast<std::size_t>(reflect(y - radius_, height_)) * width_;
    Cf* dst = s.data() + static_cast<std::size_t>(y) * nx_;
    for (int x = 0; x < pw; ++x) dst[x] = Cf(src[xs[x]], 0.0f);
    std::fill(dst + pw, dst + nx_, Cf(0.0f, 0.0f));
  }
  forward(s, ph, buf);

  Eigen::FFT<float> fft = makeFft();
  const std::size_t out_n = static_cast<std::size_t>(width_) * height_;
  out_a.resize(out_n);
  out_b.resize(out_n);
  for (std::size_t i = 0; i < spectra_.size(); ++i) {
    const Cf* k = spectra_[i].data();
    for (std::size_t j = 0; j < n; ++j) q[j] = s[j] * k[j];
    // Inverse over ky (rows of the transposed layout), then keep only output rows y.
    for (int x = 0; x < nx_; ++x)
      fft.inv(buf.data() + static_cast<std::size_t>(x) * ny_, q.data() + static_cast<std::size_t>(x) * ny_, ny_);
    transpose(buf.data() + radius_, nx_, height_, ny_, q.data(), nx_);
    for (int y = 0; y < height_; ++y) {
      Cf* row = buf.data() + static_cast<std::size_t>(y) * nx_;
      fft.inv(row, q.data() + static_cast<std::size_t>(y) * nx_, nx_);
      float* a = out_a.data() + static_cast<std::size_t>(y) * width_;
      float* b = out_b.data() + static_cast<std::size_t>(y) * width_;
      for (int x = 0; x < width_; ++x) {
        a[x] = row[x + radius_].real();
        b[x] = row[x + radius_].imag();
      }
    }
    sink(i, out_a.data(), has_b_[i] ? out_b.data() : nullptr);
  }
}

}  // namespace pcl_terrain::texton
