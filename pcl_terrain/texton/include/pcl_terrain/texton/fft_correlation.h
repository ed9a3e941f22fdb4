#pragma once
/// \file fft_correlation.h
/// \brief 2-D correlation through the FFT for the large oblique filters that neither cropping nor
/// separation makes cheap; same definition and borders as correlateDirect().

#include <pcl_terrain/texton/filter_kernel.h>
#include <pcl_terrain/texton/gray_image.h>

#include <complex>
#include <vector>

namespace pcl_terrain::texton {

/// \brief One image's mirrored padding and spectrum, reused for every kernel of a bank.
///
/// Why: an oblique 49x49 oriented filter costs 2401 multiply-adds per pixel directly; through the
/// FFT it costs one inverse 2-D transform per *two* kernels (two real outputs packed into one
/// complex transform) plus one forward transform per pair of kernels. Transform sizes are the
/// next 2^a 3^b 5^c above image + 2 * radius, so circular wrap never reaches the output pixels.
class FftCorrelator {
 public:
  /// \brief Prepares image for kernels of half-size up to radius [px].
  FftCorrelator(const GrayImage& image, int radius);
  /// \brief Correlates with a and (if b is not null) b; outputs have the image's size.
  /// \note Kernels larger than 2 radius + 1 are refused with std::invalid_argument.
  void correlatePair(const Kernel& a, const Kernel* b, GrayImage& out_a, GrayImage* out_b) const;

  /// \brief Smallest 2^a 3^b 5^c >= n.
  static int fastSize(int n);

 private:
  int width_ = 0, height_ = 0, radius_ = 0, nx_ = 0, ny_ = 0;
  std::vector<std::complex<float>> spectrum_;
};

}  // namespace pcl_terrain::texton
