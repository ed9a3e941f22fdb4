#pragma once
/// \file spectral_pairs.h
/// \brief FFT correlation of one image with a fixed list of kernel pairs whose spectra are
/// computed once per image size (private to the module; FilterBank caches one per size).

#include <pcl_terrain/texton/filter_kernel.h>
#include <pcl_terrain/texton/gray_image.h>

#include <complex>
#include <functional>
#include <vector>

namespace pcl_terrain::texton {

/// \brief Same definition, borders and transform size as FftCorrelator, restructured for speed.
///
/// Why: FftCorrelator transforms both kernels of a pair for every image, and its column passes
/// gather with a stride of a whole row. Here (1) the pair spectra are made once per image size,
/// pre-scaled by 1 / (nx ny) so the inverse needs no scaling pass; (2) spectra are kept
/// transposed ([kx][ky]) so that every 1-D transform runs over contiguous memory, with one blocked
/// transpose per 2-D transform; (3) rows that are all zero are not transformed, and the inverse's
/// second pass runs only over the output rows. Each inverse still returns two real filters (real
/// and imaginary part), as in FftCorrelator.
class SpectralPairs {
 public:
  /// \brief One pair: a, and b or nullptr.
  using Pair = std::pair<const Kernel*, const Kernel*>;
  /// \brief Receives pair index i and the two width x height outputs (b's is nullptr without b).
  using Sink = std::function<void(std::size_t i, const float* out_a, const float* out_b)>;

  /// \brief Spectra of pairs for images of width x height [px] and kernels of half-size <= radius [px].
  /// \throws std::invalid_argument for a kernel larger than 2 radius + 1.
  SpectralPairs(int width, int height, int radius, const std::vector<Pair>& pairs);

  /// \brief Correlates image (of the prepared size) with every pair, in order.
  void apply(const GrayImage& image, const Sink& sink) const;

  /// \brief Image width [px] the spectra are for.
  int width() const { return width_; }
  /// \brief Image height [px] the spectra are for.
  int height() const { return height_; }

 private:
  using Cf = std::complex<float>;
  // Forward 2-D transform of a row-major ny x nx grid whose rows >= used_rows are taken as zero
  // (never read); the result is transposed (nx x ny). buf is scratch of the same size.
  void forward(std::vector<Cf>& grid, int used_rows, std::vector<Cf>& buf) const;

  int width_ = 0, height_ = 0, radius_ = 0, nx_ = 0, ny_ = 0;
  std::vector<std::vector<Cf>> spectra_;  // one per pair, transposed, scaled by 1 / (nx ny)
  std::vector<bool> has_b_;
};

}  // namespace pcl_terrain::texton
