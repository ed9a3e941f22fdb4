#pragma once
/// \file hough_ground_segmentation.h
/// \brief Ground of a whole scan (360-degree LiDAR, survey cloud, RGB-D frame) by cell-wise plane
/// Hough votes: ground indices, per-point labels and a traversability grid.

#include <pcl_terrain/ground/ground_segmenter.h>

#include <pcl/filters/filter_indices.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <vector>

namespace pcl_terrain {

/// \brief Segments the ground of a whole scan; a pcl::FilterIndices whose kept points are the
/// ground (setNegative(true) gives the rest of the finite points: a non-finite point is removed in
/// both modes, as by PCL's PassThrough; setKeepOrganized() and getRemovedIndices() as in every PCL
/// filter).
///
/// Input frame: the sensor frame of the mount (x forward, y left, z up, origin at the sensor), or
/// the robot frame with setInputFrame(CloudFrame::Robot). The scan is cut into polar cells around
/// the sensor; each cell votes with the bit-sliced kernels in a small Hough space relative to the
/// ground its inner neighbours predict, so ground that is not one plane (slopes, crowned roads,
/// ramps) and a sensor whose attitude is unknown are followed cell by cell. docs/GROUND.md
/// describes every step. Coordinates larger than 1e4 m (UTM, ECEF-like offsets) are re-centred on
/// the cloud's bounding-box centre in double precision first
/// (GroundSegmentationResult::origin_offset).
template <typename PointT>
class HoughGroundSegmentation : public pcl::FilterIndices<PointT> {
 public:
  using Ptr = std::shared_ptr<HoughGroundSegmentation<PointT>>;
  using ConstPtr = std::shared_ptr<const HoughGroundSegmentation<PointT>>;
  using PointCloud = pcl::PointCloud<PointT>;

  /// \brief A segmentation with the default settings.
  explicit HoughGroundSegmentation(bool extract_removed_indices = false);
  /// \brief A segmentation with the given settings; throws std::invalid_argument if impossible.
  explicit HoughGroundSegmentation(const GroundSegmentationSettings& settings,
                                   bool extract_removed_indices = false);

  /// \brief Replaces all settings (forgets the priors); throws std::invalid_argument if impossible.
  void setSettings(const GroundSegmentationSettings& settings);
  /// \brief All settings.
  const GroundSegmentationSettings& getSettings() const { return core_.settings(); }
  /// \brief Where the sensor sits (height [m], pitch, roll [rad]); throws std::invalid_argument if
  /// impossible.
  void setSensorMount(const SensorMount& mount);
  /// \brief Which frame the input cloud is in (default CloudFrame::Sensor).
  void setInputFrame(CloudFrame frame);
  /// \brief Points horizontally nearer than min or farther than max from the sensor never vote [m];
  /// throws std::invalid_argument unless 0 <= min < max.
  void setRange(double min_range, double max_range);
  /// \brief Carry cell planes over to the next scan as priors (a sequence of scans of one sensor).
  void setUsePriors(bool use);
  /// \brief Forgets the priors of earlier scans.
  void resetPriors() { core_.resetPriors(); }

  /// \brief Segments the input (cloud and indices). Returns false with a status that says why if no
  /// ground could be computed; never throws on bad data.
  bool segment(GroundSegmentationResult& result);
  /// \brief Segments and writes one label per input point, in the input's order, width and height:
  /// label 1 ground, 0 non-ground (and points outside the indices).
  bool segment(pcl::PointCloud<pcl::PointXYZL>& labels, GroundSegmentationResult& result);
  /// \brief The traversability grid of the last segmentation (robot frame).
  const TraversabilityGrid& getGrid() const { return core_.grid(); }
  /// \brief The result of the last segmentation.
  const GroundSegmentationResult& getResult() const { return result_; }

 protected:
  using pcl::FilterIndices<PointT>::input_;
  using pcl::FilterIndices<PointT>::indices_;
  using pcl::FilterIndices<PointT>::fake_indices_;
  using pcl::FilterIndices<PointT>::negative_;
  using pcl::FilterIndices<PointT>::extract_removed_indices_;
  using pcl::FilterIndices<PointT>::removed_indices_;
  using pcl::FilterIndices<PointT>::filter_name_;
  using pcl::FilterIndices<PointT>::initCompute;
  using pcl::FilterIndices<PointT>::deinitCompute;

  /// \brief Indices of the ground points (or of the rest with setNegative(true)).
  void applyFilter(pcl::Indices& indices) override;

 private:
  /// \brief Applies edit to a copy of the settings, then setSettings() (validated), as the other
  /// classes' setters do.
  template <typename Edit>
  void editSettings(const Edit& edit) {
    GroundSegmentationSettings s = core_.settings();
    edit(s);
    setSettings(s);
  }
  /// \brief Copies the indexed points into x_, y_, z_, re-centring large coordinates; false if
  /// none.
  bool gatherPoints(GroundSegmentationResult& result);
  /// \brief segment() once initCompute() succeeded.
  bool run(GroundSegmentationResult& result);

  GroundSegmenter core_;
  GroundSegmentationResult result_;
  std::vector<float> x_, y_, z_;  // the indexed points, reused between scans
};

}  // namespace pcl_terrain

#ifdef PCL_NO_PRECOMPILE
#include <pcl_terrain/ground/impl/hough_ground_segmentation.hpp>
#endif
