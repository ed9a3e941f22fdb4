#pragma once
/// \file drivable_ground_filter.h
/// \brief A pcl::FilterIndices that keeps the points on the drivable plane found by the Hough classifier.

#include <pcl_terrain/hough/hough_plane_classifier.h>

#include <pcl/filters/filter_indices.h>

namespace pcl_terrain {

/// \brief Keeps the points within a distance of the drivable plane (floor, passable ramp,
/// plateau or canyon); keeps none if the terrain is an obstacle or not passable.
/// setNegative(true) gives the rest; getRemovedIndices() works as in every PCL FilterIndices.
/// Input frame: the sensor frame of the classifier's SensorMount.
template <typename PointT>
class DrivableGroundFilter : public pcl::FilterIndices<PointT> {
 public:
  using Ptr = std::shared_ptr<DrivableGroundFilter<PointT>>;
  using ConstPtr = std::shared_ptr<const DrivableGroundFilter<PointT>>;

  /// \brief Filter with the paper's classifier parameters.
  explicit DrivableGroundFilter(bool extract_removed_indices = false);

  /// \brief Classifier settings; throws std::invalid_argument if impossible.
  void setClassifierParameters(const HoughClassifierParameters& parameters) { classifier_.setParameters(parameters); }
  /// \brief Classifier settings.
  const HoughClassifierParameters& getClassifierParameters() const { return classifier_.getParameters(); }
  /// \brief Largest distance of a kept point from the refined plane [m] (default 0.1).
  void setDistanceThreshold(double distance);
  /// \brief Largest distance of a kept point from the refined plane [m].
  double getDistanceThreshold() const { return distance_threshold_; }
  /// \brief The classification of the last filter() call.
  const TerrainClassification& getClassification() const { return classification_; }

 protected:
  using pcl::FilterIndices<PointT>::input_;
  using pcl::FilterIndices<PointT>::indices_;
  using pcl::FilterIndices<PointT>::negative_;
  using pcl::FilterIndices<PointT>::extract_removed_indices_;
  using pcl::FilterIndices<PointT>::removed_indices_;
  using pcl::FilterIndices<PointT>::filter_name_;

  /// \brief Indices of the kept points.
  void applyFilter(pcl::Indices& indices) override;

 private:
  HoughPlaneClassifier<PointT> classifier_;
  double distance_threshold_ = 0.1;
  TerrainClassification classification_;
};

}  // namespace pcl_terrain

#ifdef PCL_NO_PRECOMPILE
#include <pcl_terrain/hough/impl/drivable_ground_filter.hpp>
#endif
