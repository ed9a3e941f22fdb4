#pragma once
/// \file hough_terrain_pipeline.h
/// \brief One frame to a drivability decision: crop, classify, drivable points, labels (seed 000).

#include <pcl_terrain/hough/drivable_ground_filter.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <optional>

namespace pcl_terrain {

/// \brief Every setting of the frame -> decision chain of pcl_terrain_classify.
struct HoughTerrainSettings {
  HoughClassifierSettings
      classifier;  ///< \brief Hough space, Algorithm 3, departures, sensor mount
  CloudFrame input_frame = CloudFrame::Sensor;  ///< \brief frame of the input clouds
  std::optional<RobotRegion>
      region;  ///< \brief region of interest in the robot frame [m] (unset: all)
  /// \brief band around the drivable plane for the drivable points [m]
  double inlier_distance = 0.1;
  /// \brief voting implementation (all give the same result)
  VoteKernel kernel = VoteKernel::Auto;
  /// \brief Throws std::invalid_argument naming the first impossible value.
  void validate() const;
};

/// \brief What one frame gave.
struct HoughTerrainResult {
  TerrainClassification
      classification;     ///< \brief class, passability, plane, counts (status says if any)
  pcl::Indices drivable;  ///< \brief input indices on the drivable plane (empty unless passable)
};

/// \brief The per-frame chain of pcl_terrain_classify as a library call, as KISS-ICP keeps its
/// pipeline in the library: the tool, the Python module and user code share it.
///
/// Input: a cloud in settings.input_frame. The region of interest is applied to the levelled points
/// inside the classifier (no point is rotated twice); the drivable points come from the
/// DrivableGroundFilter (points within inlier_distance of a passable plane).
template <typename PointT>
class HoughTerrainPipeline {
 public:
  using PointCloud = pcl::PointCloud<PointT>;

  /// \brief A pipeline with the given settings; throws std::invalid_argument if impossible.
  explicit HoughTerrainPipeline(const HoughTerrainSettings& settings = HoughTerrainSettings());
  /// \brief The settings.
  const HoughTerrainSettings& settings() const { return settings_; }

  /// \brief Classifies one frame and finds its drivable points. Never throws on bad data: an empty
  /// or unusable cloud gives a classification whose status says why.
  HoughTerrainResult process(const typename PointCloud::ConstPtr& cloud);

  /// \brief The cloud's points with label 1 at the drivable indices and 0 elsewhere, in the input's
  /// order, width and height (the --labels file).
  static pcl::PointCloud<pcl::PointXYZL> labelCloud(const PointCloud& cloud,
                                                    const pcl::Indices& drivable);

 private:
  HoughTerrainSettings settings_;
  DrivableGroundFilter<PointT>
      filter_;  // kept: its classifier reuses the Hough space between frames
};

}  // namespace pcl_terrain

#ifdef PCL_NO_PRECOMPILE
#include <pcl_terrain/hough/impl/hough_terrain_pipeline.hpp>
#endif
