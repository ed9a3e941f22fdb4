#pragma once
/// \file convolution.h
/// \brief 2-D filtering (correlation, mirrored borders): a literal reference and a fast plan that
/// crops negligible tails and splits the kernel into separable rank-1 terms where that is cheaper.

#include <pcl_terrain/texton/filter_kernel.h>
#include <pcl_terrain/texton/gray_image.h>
#include <pcl_terrain/texton/texton_kernel.h>

#include <vector>

namespace pcl_terrain::texton {

/// \brief Literal 2-D correlation out(x, y) = sum k(dx, dy) in(x + dx, y + dy), double
/// accumulation, borders mirrored without repeating the edge pixel. The oracle for ConvolutionPlan;
/// slow.
GrayImage correlateDirect(const GrayImage& image, const Kernel& kernel);

/// \brief A kernel prepared for fast filtering.
///
/// Why: the VGG banks use 49x49 supports, 2401 multiply-adds per pixel and filter. Most of that
/// support is negligible tail, and Gaussians, LoGs and axis-aligned oriented filters are sums of a
/// few outer products. The plan (1) drops symmetric pairs of border rows/columns while their
/// summed |weight| stays below crop_tolerance * sum|k|, (2) takes the SVD k = sum s_i u_i v_i^T and
/// keeps the fewest terms whose residual has sum|r| <= rank_tolerance * sum|k|, and (3) uses those
/// terms when r (w + h) < w h, else the cropped kernel directly.
/// \note The error against correlateDirect is at most (crop_tolerance + rank_tolerance) * sum|k| *
/// max|in|.
class ConvolutionPlan {
 public:
  /// \brief Plan for kernel with the stated relative L1 tolerances (dimensionless).
  explicit ConvolutionPlan(const Kernel& kernel, double crop_tolerance = 1e-5,
                           double rank_tolerance = 1e-4);

  /// \brief Filters image; the output has the input's size. Plain loops, one pass over the output
  /// per tap: the path before the speed work (FilterBank::applyLegacy) and the reference for
  /// applyTo.
  GrayImage apply(const GrayImage& image) const;
  /// \brief The same into out (image.size() floats, overwritten), without allocating per call, with
  /// the sums in SIMD registers (kernel chooses the instruction set); bit-identical to apply().
  void applyTo(const GrayImage& image, float* out, TextonKernel kernel = TextonKernel::Auto) const;

  /// \brief Number of rank-1 terms used, 0 when the plan is a direct 2-D correlation.
  int rank() const { return separable_ ? static_cast<int>(cols_.size()) : 0; }
  /// \brief Multiply-adds per output pixel of apply().
  int costPerPixel() const { return separable_ ? rank() * (width_ + height_) : width_ * height_; }
  /// \brief Width of the cropped kernel [px].
  int width() const { return width_; }
  /// \brief Height of the cropped kernel [px].
  int height() const { return height_; }

 private:
  int width_ = 0, height_ = 0;
  bool separable_ = false;
  std::vector<float> dense_;                     // cropped kernel, row-major
  std::vector<std::vector<float>> rows_, cols_;  // rank-1 terms: k ~ sum cols_[i] rows_[i]^T
  void applyPlain(const GrayImage& image, float* out) const;
};

}  // namespace pcl_terrain::texton
