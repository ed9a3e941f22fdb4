#pragma once
/// \file hough_plane_classifier.h
/// \brief Drivable-ground classification from one range snapshot (seed 000).

#include <pcl_terrain/hough/decision_thresholds.h>
#include <pcl_terrain/hough/terrain_classification.h>

#include <pcl/pcl_base.h>
#include <pcl/point_cloud.h>

#include <Eigen/Geometry>

#include <vector>

namespace pcl_terrain {

/// \brief Input points rotated into the levelled robot frame, as coordinate arrays [m].
///
/// Without indices every point of the cloud is kept in order, non-finite ones included: they cast
/// no vote and no refinement uses them, and skipping the compaction lets the rotation vectorise.
/// With indices only the finite indexed points are kept. finite counts the finite ones (#PC).
struct LevelledPoints {
  std::vector<float> x, y, z;  ///< \brief coordinates [m]
  std::size_t finite = 0;      ///< \brief how many of them are finite and within max_range (#PC) [count]
  std::size_t finite_any_range = 0;  ///< \brief finite ones wherever they lie (the valid-pixel test) [count]
  /// \brief View for the voting kernels.
  VotePoints view() const { return VotePoints{x.data(), y.data(), z.data(), x.size()}; }
};

/// \brief Classifies the terrain in front of the robot as floor, ramp, plateau, canyon or obstacle.
///
/// Input: a cloud in the sensor frame (x forward, y left, z up, metres, origin at the sensor),
/// organised or not, with optional indices. The points are rotated by the SensorMount's pitch and
/// roll (or a full sensor-to-robot transform) into the levelled robot frame, vote in a
/// PlaneHoughSpace, and Algorithm 3 decides on the bins:
/// - floor if hits(floor bin) > t_h * #PC;
/// - else type(bin_max) if fewer than t_n bins exceed t_m * hits(bin_max) and hits(bin_max) > t_p * #PC;
/// - else obstacle.
/// type(bin_max): horizontal at the floor's distance -> floor, horizontal above -> plateau, below ->
/// canyon, inclined -> ramp.
/// Optional departures (the "extended" preset, all off in "paper" and "planetary"; docs/HOUGH.md):
/// voting range, floor must lead, dominant share (HoughClassifierParameters), ramps typed by the
/// refined plane (setRampFromRefinedPlane) and the obstacle check (setObstacleCheck).
template <typename PointT>
class HoughPlaneClassifier : public pcl::PCLBase<PointT> {
 public:
  using Ptr = std::shared_ptr<HoughPlaneClassifier<PointT>>;
  using ConstPtr = std::shared_ptr<const HoughPlaneClassifier<PointT>>;
  using PointCloud = pcl::PointCloud<PointT>;

  /// \brief Builds a classifier with the paper's parameters.
  HoughPlaneClassifier();
  /// \brief Builds a classifier with the given parameters; throws std::invalid_argument if impossible.
  explicit HoughPlaneClassifier(const HoughClassifierParameters& parameters);

  /// \brief Replaces all parameters; throws std::invalid_argument if impossible.
  void setParameters(const HoughClassifierParameters& parameters);
  /// \brief All parameters.
  const HoughClassifierParameters& getParameters() const { return parameters_; }
  /// \brief Sensor height above the robot's floor [m].
  void setSensorHeight(double height);
  /// \brief Sensor pitch (positive looking down) and roll [rad].
  void setSensorAttitude(double pitch, double roll);
  /// \brief Full sensor-to-robot transform: its rotation levels the points and its z translation is
  /// the sensor height (x, y translation does not matter for the Hough origin, kept at the sensor).
  void setSensorTransform(const Eigen::Affine3f& robot_from_sensor);
  /// \brief Not in the seed: the obstacle check after Algorithm 3 (see ObstacleCheck); throws
  /// std::invalid_argument if a value is impossible.
  void setObstacleCheck(const ObstacleCheck& check);
  /// \brief The obstacle check's settings (look-ahead [m], height [m], share [fraction]).
  const ObstacleCheck& getObstacleCheck() const { return parameters_.obstacle_check; }
  /// \brief Not in the seed: a horizontal decisive bin whose refined plane is inclined by at least
  /// min_incline [rad] is typed ramp; throws std::invalid_argument if min_incline is outside [0, pi/2].
  void setRampFromRefinedPlane(bool enabled, double min_incline = deg2rad(5.0));
  /// \brief Whether horizontal bins are typed by their refined plane's inclination.
  bool getRampFromRefinedPlane() const { return parameters_.ramp_from_refined_plane; }
  /// \brief Rotation from the sensor frame into the levelled robot frame.
  const Eigen::Matrix3f& getRobotFromSensorRotation() const { return robot_from_sensor_; }
  /// \brief The input points (after indices) levelled into the robot frame (see LevelledPoints).
  void levelPoints(LevelledPoints& out);
  /// \brief Which voting kernel to use (all give the same result; Auto picks the fastest).
  void setVoteKernel(VoteKernel kernel) { kernel_ = kernel; }

  /// \brief Classifies the input cloud (and indices). Returns false and a result with status
  /// Error or InsufficientData if no class could be assigned; never throws on bad data.
  bool classify(TerrainClassification& result);

  /// \brief Indices (into the input cloud) of the points within max_distance [m] of the result's
  /// refined plane, measured in the robot frame. Empty if the result has no plane.
  void planeInliers(const TerrainClassification& result, double max_distance, pcl::Indices& inliers);

 protected:
  using pcl::PCLBase<PointT>::input_;
  using pcl::PCLBase<PointT>::indices_;
  using pcl::PCLBase<PointT>::initCompute;
  using pcl::PCLBase<PointT>::deinitCompute;
  /// \brief Class name used in messages.
  const std::string& getClassName() const { return class_name_; }

 private:
  /// \brief setParameters for decision settings: keeps the levelling rotation of setSensorTransform.
  void setParametersKeepingRotation(const HoughClassifierParameters& parameters);

  HoughClassifierParameters parameters_;
  PlaneHoughSpace::Ptr space_;  // reused between calls unless a result still holds it
  LevelledPoints levelled_;     // reused between calls: no allocation or zeroing per frame
  Eigen::Matrix3f robot_from_sensor_ = Eigen::Matrix3f::Identity();
  VoteKernel kernel_ = VoteKernel::Auto;
  std::string class_name_ = "HoughPlaneClassifier";
};

}  // namespace pcl_terrain

#ifdef PCL_NO_PRECOMPILE
#include <pcl_terrain/hough/impl/hough_plane_classifier.hpp>
#endif
