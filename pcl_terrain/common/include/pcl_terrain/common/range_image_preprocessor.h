#pragma once
/// \file range_image_preprocessor.h
/// \brief Clean an organised range-sensor cloud and put it into the robot frame (seed 003, section
/// III A, Fig. 2).

#include <pcl_terrain/common/sensor_mount.h>

#include <pcl/filters/filter.h>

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

/// \brief Every setting of the range-image clean-up (defaults: what worked on the seed's SR-3000
/// frames).
struct RangeImageSettings {
  std::vector<PixelRect> masks;  ///< \brief rectangles removed first (the robot's own body) [px]
  double jump_absolute = 0.03;  ///< \brief depth jump that marks a discontinuity, absolute part [m]
  double jump_relative = 0.02;  ///< \brief ... plus this much per metre of range [m/m]
  /// \brief A pixel between two neighbours that jump is mixed if farther than this fraction of the
  /// jump threshold from both [fraction]
  double mixed_margin = 0.3;
  int smoothing = 3;  ///< \brief edge-preserving mean kernel side, odd; 1 disables [px]
  /// \brief Throws std::invalid_argument naming the value: negative mask sizes, jump parts not
  /// finite or < 0, a margin outside [0, 1], a smoothing kernel that is even or < 1.
  void validate() const;
};

/// \brief Mask the robot body, drop mixed pixels, smooth slightly, then level and place the points
/// into the robot frame with the sensor mount.
///
/// Input: an organised cloud in the sensor frame, origin at the optical centre (every point lies
/// on its pixel's ray from the origin; REP-103 axes x forward, y left, z up). Output: the same
/// width x height, removed pixels set to NaN (is_dense false), points in the robot frame
/// (common/sensor_mount.h: levelled, the robot's floor at z = 0). Non-xyz fields are kept.
/// Steps run in this order because smoothing across a mixed pixel would smear it into its
/// neighbours, and levelling must come last since smoothing works along the sensor's rays.
template <typename PointT>
class RangeImagePreprocessor : public pcl::Filter<PointT> {
 public:
  using Ptr = std::shared_ptr<RangeImagePreprocessor<PointT>>;
  using ConstPtr = std::shared_ptr<const RangeImagePreprocessor<PointT>>;
  using PointCloud = typename pcl::Filter<PointT>::PointCloud;

  RangeImagePreprocessor() { this->filter_name_ = "RangeImagePreprocessor"; }

  /// \brief All clean-up settings; throws std::invalid_argument (RangeImageSettings::validate()).
  void setSettings(const RangeImageSettings& settings);
  /// \brief All clean-up settings.
  const RangeImageSettings& getSettings() const { return settings_; }
  /// \brief Add an image rectangle to mask out (the robot's own body); throws on negative sizes.
  void addMaskRegion(const PixelRect& rect);
  /// \brief Forget all mask rectangles.
  void clearMaskRegions() { settings_.masks.clear(); }
  /// \brief Depth jump that marks a discontinuity: absolute [m] + relative [per m of range]; throws
  /// unless both finite and >= 0.
  void setJumpThreshold(double absolute, double relative);
  /// \brief Mixed-pixel margin as a fraction of the jump threshold; throws outside [0, 1].
  void setMixedMargin(double fraction);
  /// \brief Smoothing kernel side [px], odd; 1 disables; throws if even or < 1.
  void setSmoothingKernel(int size);
  /// \brief Where the sensor sits on the robot; the output is in the robot frame. Throws
  /// std::invalid_argument for an impossible mount (SensorMount::validate()).
  void setSensorMount(const SensorMount& mount);
  /// \brief Where the sensor sits on the robot (default: SensorMount{}).
  const SensorMount& getSensorMount() const { return mount_; }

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
  /// \brief Applies edit to a copy of the settings, then setSettings() (validated).
  template <typename Edit>
  void editSettings(const Edit& edit) {
    RangeImageSettings s = settings_;
    edit(s);
    setSettings(s);
  }

  RangeImageSettings settings_;
  SensorMount mount_;
  std::size_t num_mixed_ = 0, num_masked_ = 0;
};

}  // namespace pcl_terrain

#ifdef PCL_NO_PRECOMPILE
#include <pcl_terrain/common/impl/range_image_preprocessor.hpp>
#endif
