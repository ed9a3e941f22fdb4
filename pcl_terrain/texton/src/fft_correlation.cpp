#include <pcl_terrain/texton/fft_correlation.h>

#include "mirror_index.h"

#include <unsupported/Eigen/FFT>

#include <stdexcept>

namespace pcl_terrain::texton {
namespace {

using Cf = std::complex<float>;

using detail::reflect;

// In-place 2-D transform, rows then columns. Eigen's inverse scales by 1/n per axis.
void fft2(std::vector<Cf>& a, int nx, int ny, bool inverse) {
  Eigen::FFT<float> fft;
  std::vector<Cf> in(std::max(nx, ny)), out(std::max(nx, ny));
  for (int y = 0; y < ny; ++y) {
    Cf* row = a.data() + static_cast<std::size_t>(y) * nx;
    std::copy(row, row + nx, in.begin());
    if (inverse)
      fft.inv(out.data(), in.data(), nx);
    else
      fft.fwd(out.data(), in.data(), nx);
    std::copy(out.begin(), out.begin() + nx, row);
  }
  for (int x = 0; x < nx; ++x) {
    for (int y = 0; y < ny; ++y) in[y] = a[static_cast<std::size_t>(y) * nx + x];
    if (inverse)
      fft.inv(out.data(), in.data(), ny);
    else
      fft.fwd(out.data(), in.data(), ny);
    for (int y = 0; y < ny; ++y) a[static_cast<std::size_t>(y) * nx + x] = out[y];
  }
}

}  // namespace

int FftCorrelator::fastSize(int n) {
  for (int m = std::max(n, 1);; ++m) {
    int r = m;
    for (int p : {2, 3, 5})
      while (r % p == 0) r /= p;
    if (r == 1) return m;
  }
}

FftCorrelator::FftCorrelator(const GrayImage& image, int radius)
    : width_(image.width), height_(image.height), radius_(radius) {
  nx_ = fastSize(width_ + 2 * radius_);
  ny_ = fastSize(height_ + 2 * radius_);
  spectrum_.assign(static_cast<std::size_t>(nx_) * ny_, Cf(0.0f, 0.0f));
  // Mirrored padding of exactly radius; the rest of the transform stays zero and never reaches
  // an output pixel because the kernel is at most 2 radius + 1 wide.
  for (int y = 0; y < height_ + 2 * radius_; ++y)
    for (int x = 0; x < width_ + 2 * radius_; ++x)
      spectrum_[static_cast<std::size_t>(y) * nx_ + x] =
          Cf(image.at(reflect(x - radius_, width_), reflect(y - radius_, height_)), 0.0f);
  fft2(spectrum_, nx_, ny_, false);
}

void FftCorrelator::correlatePair(const Kernel& a, const Kernel* b, GrayImage& out_a,
                                  GrayImage* out_b) const {
  for (const Kernel* k : {&a, b})
    if (k && (k->width > 2 * radius_ + 1 || k->height > 2 * radius_ + 1))
      throw std::invalid_argument("FftCorrelator: kernel larger than the prepared radius");
  // Flipped kernels, a in the real and b in the imaginary part: correlation = convolution with the
  // flipped kernel, and the two real results come back as the real and imaginary parts.
  std::vector<Cf> q(static_cast<std::size_t>(nx_) * ny_, Cf(0.0f, 0.0f));
  auto place = [&](const Kernel& k, bool imag) {
    const int rx = k.width / 2, ry = k.height / 2;
    for (int dy = -ry; dy <= ry; ++dy)
      for (int dx = -rx; dx <= rx; ++dx) {
        const int x = (-dx + nx_) % nx_, y = (-dy + ny_) % ny_;
        auto& v = q[static_cast<std::size_t>(y) * nx_ + x];
        v += imag ? Cf(0.0f, k.at(dx, dy)) : Cf(k.at(dx, dy), 0.0f);
      }
  };
  place(a, false);
  if (b) place(*b, true);
  fft2(q, nx_, ny_, false);
  for (std::size_t i = 0; i < q.size(); ++i) q[i] *= spectrum_[i];
  fft2(q, nx_, ny_, true);
  out_a = GrayImage(width_, height_);
  if (out_b) *out_b = GrayImage(width_, height_);
  for (int y = 0; y < height_; ++y)
    for (int x = 0; x < width_; ++x) {
      const Cf v = q[static_cast<std::size_t>(y + radius_) * nx_ + x + radius_];
      out_a.at(x, y) = v.real();
      if (out_b) out_b->at(x, y) = v.imag();
    }
}

}  // namespace pcl_terrain::texton
