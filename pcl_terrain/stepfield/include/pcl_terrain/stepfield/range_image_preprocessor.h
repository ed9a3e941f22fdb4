#pragma once
/// \file range_image_preprocessor.h
/// \brief Clean an organised range-sensor cloud and level it (seed 003, section III A, Fig. 2).

#include <pcl/filters/filter.h>

#include <Eigen/Core>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace pcl_terrain {

/// \brief Image rectangle in pixels: columns [col, col + width), rows [row, row + height).
struct PixelRect {
  int col = 0;     ///< \brief first column [px]
  int row = 0;     ///< \brief first row [px]
  int width = 0;   ///< \brief columns [px]
  int height = 0;  ///< \brief rows [px]
};

/// \brief Mask the robot body, drop mixed pixels, smooth slightly, then level by pitch and roll.
///
/// Input: an organised cloud in the sensor frame, origin at the optical centre (every point lies
/// on its pixel's ray from the origin; REP-103 axes x forward, y left, z up). Output: the same
/// width x height, removed pixels set to NaN (is_dense false), points rotated into the levelled
/// frame p' = R p with R = Ry(pitch) Rx(roll) (or the rotation given). Non-xyz fields are kept.
/// Steps run in this order because smoothing across a mixed pixel would smear it into its
/// neighbours, and levelling must come last since smoothing works along the sensor's rays.
template <typename PointT>
class RangeImagePreprocessor : public pcl::Filter<PointT> {
 public:
  using Ptr = std::shared_ptr<RangeImagePreprocessor<PointT>>;
  using ConstPtr = std::shared_ptr<const RangeImagePreprocessor<PointT>>;
  using PointCloud = typename pcl::Filter<PointT>::PointCloud;

  RangeImagePreprocessor() { this->filter_name_ = "RangeImagePreprocessor"; }

  /// \brief Add an image rectangle to mask out (the robot's own body); throws on negative sizes.
  void addMaskRegion(const PixelRect& rect);
  /// \brief Forget all mask rectangles.
  void clearMaskRegions() { mask_rects_.clear(); }
  /// \brief The mask rectangles [px].
  const std::vector<PixelRect>& getMaskRegions() const { return mask_rects_; }

  /// \brief Depth jump that marks a discontinuity: absolute [m] + relative [per m of range]
  /// (defaults 0.03 m + 0.02 * range); throws unless both finite and >= 0.
  void setJumpThreshold(double absolute, double relative);
  /// \brief Absolute part of the jump threshold [m].
  double getJumpAbsolute() const { return jump_abs_; }
  /// \brief Relative part of the jump threshold [m per m].
  double getJumpRelative() const { return jump_rel_; }
  /// \brief Mixed pixel: between its two neighbours on a row or column that jump, and farther
  /// than this fraction of the jump threshold from both (default 0.3); throws outside [0, 1].
  void setMixedMargin(double fraction);
  /// \brief Mixed-pixel margin as a fraction of the jump threshold.
  double getMixedMargin() const { return mixed_margin_; }
  /// \brief Smoothing kernel side [px], odd; 1 disables (default 3); throws if even or < 1.
  void setSmoothingKernel(int size);
  /// \brief Smoothing kernel side [px].
  int getSmoothingKernel() const { return kernel_; }
  /// \brief Level by the robot's attitude: roll about x, pitch about y (positive = nose down) [rad].
  void setAttitude(double roll, double pitch);
  /// \brief Level by an explicit rotation sensor -> levelled frame.
  void setLevellingRotation(const Eigen::Matrix3f& rotation) { rotation_ = rotation; }
  /// \brief Rotation sensor -> levelled frame.
  const Eigen::Matrix3f& getLevellingRotation() const { return rotation_; }

  /// \brief Pixels dropped as mixed by the last filter() call.
  std::size_t getNumMixedRemoved() const { return num_mixed_; }
  /// \brief Pixels dropped by the mask in the last filter() call (valid ones only).
  std::size_t getNumMasked() const { return num_masked_; }

 protected:
  using pcl::Filter<PointT>::input_;
  using pcl::Filter<PointT>::filter_name_;
  using pcl::Filter<PointT>::getClassName;

  /// \brief Runs the four steps; an unorganised or empty input gives an empty output and PCL_ERROR.
  void applyFilter(PointCloud& output) override;

 private:
  std::vector<PixelRect> mask_rects_;
  double jump_abs_ = 0.03, jump_rel_ = 0.02;
  double mixed_margin_ = 0.3;
  int kernel_ = 3;
  Eigen::Matrix3f rotation_ = Eigen::Matrix3f::Identity();
  std::size_t num_mixed_ = 0, num_masked_ = 0;
};

}  // namespace pcl_terrain

#ifdef PCL_NO_PRECOMPILE
#include <pcl_terrain/stepfield/impl/range_image_preprocessor.hpp>
#endif
