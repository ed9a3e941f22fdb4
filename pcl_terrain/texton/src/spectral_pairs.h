#pragma once
/// \file spectral_pairs.h
/// \brief FFT correlation of one image with a fixed list of kernel pairs whose spectra are
/// computed once per image size (private to the module; FilterBank caches one per size).

#include <pcl_terrain/texton/batch_fft.h>
#include <pcl_terrain/texton/filter_kernel.h>
#include <pcl_terrain/texton/gray_image.h>
#include <pcl_terrain/texton/texton_kernel.h>

#include <functional>
#include <vector>

namespace pcl_terrain::texton {

/// \brief Same definition, borders and transform size as FftCorrelator, restructured for speed.
///
/// Why: FftCorrelator transforms both kernels of a pair for every image, one scalar kissfft at a
/// time with strided column gathers. Here (1) the pair spectra are made once per image size,
/// pre-scaled by 1 / (nx ny) so the inverse needs no scaling pass; (2) every 1-D pass is a
/// batchFft, vectorised across transforms, on split real/imaginary planes; (3) zero padding is
/// never stored or read, the spectrum product is fused into the inverse's first read, and the
/// inverse computes only the output columns' second pass and writes only output pixels, straight
/// into the two output images. Each inverse still returns two real filters (real and imaginary
/// part). Layouts: image spectrum and kernel spectra [ky / 8][kx][ky % 8] (blocks of 8 ky, so each
/// batch of the inverse's first pass reads them as one sequential stream; see BatchFftIo).
class SpectralPairs {
 public:
  /// \brief One pair: a, and b or nullptr.
  using Pair = std::pair<const Kernel*, const Kernel*>;
  /// \brief Receives pair index i and the two width x height outputs (b's is nullptr without b).
  using Sink = std::function<void(std::size_t i, const float* out_a, const float* out_b)>;

  /// \brief Spectra of pairs for images of width x height [px] and kernels of half-size <= radius
  /// [px]. \throws std::invalid_argument for a kernel larger than 2 radius + 1.
  SpectralPairs(int width, int height, int radius, const std::vector<Pair>& pairs);

  /// \brief Correlates image (of the prepared size) with every pair, in order.
  void apply(const GrayImage& image, const Sink& sink,
             TextonKernel kernel = TextonKernel::Auto) const;

  /// \brief Image width [px] the spectra are for.
  int width() const { return width_; }
  /// \brief Image height [px] the spectra are for.
  int height() const { return height_; }

 private:
  // 2-D forward transform of a rows x cols grid (row-major, stride cols; im may be null = real)
  // whose zero padding up to ny_ x nx_ is implicit; result [ky / 8][kx][ky % 8] into out_re /
  // out_im (spectrumSize() floats each). tmp_re / tmp_im: scratch of nx_ * ny_ floats each.
  void forward(const float* re, const float* im, int rows, int cols, float* tmp_re, float* tmp_im,
               float* out_re, float* out_im, TextonKernel kernel) const;

  // ky per spectrum block; floats per blocked spectrum plane (the last block padded to kBlock ky).
  static constexpr int kBlock = 8;
  std::size_t spectrumSize() const {
    return static_cast<std::size_t>((ny_ + kBlock - 1) / kBlock) * kBlock * nx_;
  }

  int width_ = 0, height_ = 0, radius_ = 0, nx_ = 0, ny_ = 0;
  BatchFftPlan plan_x_, plan_y_;
  std::vector<std::vector<float>> spectra_re_,
      spectra_im_;  // one per pair, blocked as above, scaled by 1 / (nx ny)
  std::vector<bool> has_b_;
};

}  // namespace pcl_terrain::texton
