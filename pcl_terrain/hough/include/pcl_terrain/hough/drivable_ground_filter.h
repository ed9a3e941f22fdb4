#pragma once
/// \file drivable_ground_filter.h
/// \brief A pcl::FilterIndices that keeps the points on the drivable plane found by the Hough
/// classifier.

#include <pcl_terrain/hough/hough_plane_classifier.h>

#include <pcl/filters/filter_indices.h>

namespace pcl_terrain {

/// \brief Keeps the points within a distance of the drivable plane (floor, passable ramp,
/// plateau or canyon); keeps none if the terrain is an obstacle or not passable.
/// setNegative(true) gives the rest of the finite points: a non-finite point is removed in both
/// modes, as by PCL's PassThrough; getRemovedIndices() works as in every PCL FilterIndices.
/// Input frame: the sensor frame of the SensorMount (or the robot frame, see setInputFrame()).
template <typename PointT>
class DrivableGroundFilter : public pcl::FilterIndices<PointT> {
 public:
  using Ptr = std::shared_ptr<DrivableGroundFilter<PointT>>;
  using ConstPtr = std::shared_ptr<const DrivableGroundFilter<PointT>>;

  /// \brief Filter with the paper's classifier parameters.
  explicit DrivableGroundFilter(bool extract_removed_indices = false);

  /// \brief Classifier settings; throws std::invalid_argument if impossible.
  void setClassifierParameters(const HoughClassifierSettings& parameters) {
    classifier_.setParameters(parameters);
    mount_given_ = true;
  }
  /// \brief Classifier settings.
  const HoughClassifierSettings& getClassifierParameters() const {
    return classifier_.getParameters();
  }
  /// \brief Where the sensor sits on the robot (height [m], pitch, roll, yaw [rad]); without it the
  /// filter assumes SensorMount{} (0.5 m, level). Throws std::invalid_argument if impossible.
  void setSensorMount(const SensorMount& mount) {
    classifier_.setSensorMount(mount);
    mount_given_ = true;
  }
  /// \brief Where the sensor sits on the robot.
  const SensorMount& getSensorMount() const { return classifier_.getSensorMount(); }
  /// \brief Sensor height above the robot's floor [m]; throws std::invalid_argument if not finite.
  void setSensorHeight(double height) {
    classifier_.setSensorHeight(height);
    mount_given_ = true;
  }
  /// \brief Sensor pitch (positive looking down) and roll [rad]; throws std::invalid_argument
  /// beyond 90 deg.
  void setSensorAttitude(double pitch, double roll) {
    classifier_.setSensorAttitude(pitch, roll);
    mount_given_ = true;
  }
  /// \brief Which frame the input cloud is in (default CloudFrame::Sensor).
  void setInputFrame(CloudFrame frame) { classifier_.setInputFrame(frame); }
  /// \brief Only points inside this rectangle of the robot frame [m] are classified and kept
  /// (unset: all).
  void setRegionOfInterest(const std::optional<RobotRegion>& region) {
    classifier_.setRegionOfInterest(region);
  }
  /// \brief Which voting kernel the classifier uses (all give the same result).
  void setVoteKernel(VoteKernel kernel) { classifier_.setVoteKernel(kernel); }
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
  /// \brief Says once, through PCL_WARN, when no mount was given and the cloud looks tilted.
  void warnIfMountLooksMissing();

  HoughPlaneClassifier<PointT> classifier_;
  bool mount_given_ = false;  // a mount (or parameters holding one) was set
  bool warned_ = false;       // the missing-mount warning was given
  double distance_threshold_ = 0.1;
  TerrainClassification classification_;
};

}  // namespace pcl_terrain

#ifdef PCL_NO_PRECOMPILE
#include <pcl_terrain/hough/impl/drivable_ground_filter.hpp>
#endif
