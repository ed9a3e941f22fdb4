#pragma once
/// \file hough_plane_classifier.h
/// \brief Drivable-ground classification from one range snapshot (seed 000).

#include <pcl_terrain/common/robot_region.h>
#include <pcl_terrain/hough/decision_thresholds.h>
#include <pcl_terrain/hough/terrain_classification.h>

#include <pcl/pcl_base.h>
#include <pcl/point_cloud.h>

#include <Eigen/Geometry>

#include <optional>
#include <vector>

namespace pcl_terrain {

/// \brief Input points levelled into the Hough frame (robot axes, origin at the sensor), as
/// coordinate arrays [m].
///
/// Without indices every point of the cloud is kept in order, non-finite ones included: they cast
/// no vote and no refinement uses them, and skipping the compaction lets the rotation vectorise.
/// With indices only the finite indexed points are kept. finite counts the finite ones (#PC).
struct LevelledPoints {
  std::vector<float> x, y, z;  ///< \brief coordinates [m]
  /// \brief how many of them are finite and within max_range (#PC) [count]
  std::size_t finite = 0;
  /// \brief finite ones wherever they lie (the valid-pixel test) [count]
  std::size_t finite_any_range = 0;
  /// \brief View for the voting kernels.
  VotePoints view() const { return VotePoints{x.data(), y.data(), z.data(), x.size()}; }
};

/// \brief Classifies the terrain in front of the robot as floor, ramp, plateau, canyon or obstacle.
///
/// Input: a cloud in the sensor frame (x forward, y left, z up, metres, origin at the sensor) or,
/// with setInputFrame(CloudFrame::Robot), already in the robot frame; organised or not, with
/// optional indices and region of interest. The points are levelled by the SensorMount into the
/// Hough frame (the robot frame's axes, origin at the sensor: the seed measures plane distances
/// from the sensor), vote in a PlaneHoughSpace, and Algorithm 3 decides on the bins:
/// - floor if hits(floor bin) > t_h * #PC;
/// - else type(bin_max) if fewer than t_n bins exceed t_m * hits(bin_max) and hits(bin_max) > t_p *
/// #PC;
/// - else obstacle.
/// type(bin_max): horizontal at the floor's distance -> floor, horizontal above -> plateau, below
/// -> canyon, inclined -> ramp. Optional departures (the "extended" preset, all off in "paper" and
/// "planetary"; docs/HOUGH.md): voting range, floor must lead, dominant share
/// (HoughClassifierSettings), ramps typed by the refined plane (setRampFromRefinedPlane) and the
/// obstacle check (setObstacleCheck).
template <typename PointT>
class HoughPlaneClassifier : public pcl::PCLBase<PointT> {
 public:
  using Ptr = std::shared_ptr<HoughPlaneClassifier<PointT>>;
  using ConstPtr = std::shared_ptr<const HoughPlaneClassifier<PointT>>;
  using PointCloud = pcl::PointCloud<PointT>;

  /// \brief Builds a classifier with the paper's parameters.
  HoughPlaneClassifier();
  /// \brief Builds a classifier with the given parameters; throws std::invalid_argument if
  /// impossible.
  explicit HoughPlaneClassifier(const HoughClassifierSettings& parameters);

  /// \brief Replaces all parameters; throws std::invalid_argument if impossible.
  void setParameters(const HoughClassifierSettings& parameters);
  /// \brief All parameters.
  const HoughClassifierSettings& getParameters() const { return parameters_; }
  /// \brief Where the sensor sits on the robot (height [m], forward [m], pitch, roll, yaw [rad], or
  /// a full transform); throws std::invalid_argument if impossible.
  void setSensorMount(const SensorMount& mount);
  /// \brief Where the sensor sits on the robot.
  const SensorMount& getSensorMount() const { return parameters_.mount; }
  /// \brief Sensor height above the robot's floor [m] (replaces a full transform given before).
  void setSensorHeight(double height);
  /// \brief Sensor pitch (positive looking down) and roll [rad] (replaces a full transform given
  /// before).
  void setSensorAttitude(double pitch, double roll);
  /// \brief Full sensor-to-robot transform [m]: its rotation levels the points and its translation
  /// places the sensor in the robot frame (z is the sensor height); see SensorMount::fromTransform.
  void setSensorTransform(const Eigen::Affine3f& robot_from_sensor);
  /// \brief Which frame the input cloud is in (default CloudFrame::Sensor). CloudFrame::Robot: the
  /// points are already levelled with the robot's floor at z = 0; only the mount's sensor position
  /// is used.
  void setInputFrame(CloudFrame frame);
  /// \brief Which frame the input cloud is in.
  CloudFrame getInputFrame() const { return input_frame_; }
  /// \brief Only points inside this rectangle of the robot frame [m] vote and get labels (unset:
  /// all). Applied to the levelled points, so no point is rotated twice; like indices, it turns off
  /// the organised cloud's valid-pixel test. Throws std::invalid_argument for an empty or
  /// non-finite box.
  void setRegionOfInterest(const std::optional<RobotRegion>& region);
  /// \brief The region of interest in the robot frame, if any.
  const std::optional<RobotRegion>& getRegionOfInterest() const { return roi_; }
  /// \brief Not in the seed: the obstacle check after Algorithm 3 (see ObstacleCheck); throws
  /// std::invalid_argument if a value is impossible.
  void setObstacleCheck(const ObstacleCheck& check);
  /// \brief The obstacle check's settings (look-ahead [m], height [m], share [fraction]).
  const ObstacleCheck& getObstacleCheck() const { return parameters_.obstacle_check; }
  /// \brief Not in the seed: a horizontal decisive bin whose refined plane is inclined by at least
  /// min_incline [rad] is typed ramp; throws std::invalid_argument if min_incline is outside [0,
  /// pi/2].
  void setRampFromRefinedPlane(bool enabled, double min_incline = deg2rad(5.0));
  /// \brief Whether horizontal bins are typed by their refined plane's inclination.
  bool getRampFromRefinedPlane() const { return parameters_.ramp_from_refined_plane; }
  /// \brief Input frame -> Hough frame (levelled, origin at the sensor): q = A p + b.
  const Eigen::Affine3f& getVotingTransform() const { return voting_from_input_; }
  /// \brief The input points (after indices and region of interest) in the Hough frame (see
  /// LevelledPoints).
  void levelPoints(LevelledPoints& out);
  /// \brief Which voting kernel to use (all give the same result; Auto picks the fastest).
  void setVoteKernel(VoteKernel kernel) { kernel_ = kernel; }

  /// \brief Classifies the input cloud (and indices). Returns false and a result with status
  /// Error or InsufficientData if no class could be assigned; never throws on bad data.
  bool classify(TerrainClassification& result);

  /// \brief Indices (into the input cloud, inside indices and region of interest) of the points
  /// within max_distance [m] of the result's refined plane. Empty if the result has no plane.
  void planeInliers(const TerrainClassification& result, double max_distance,
                    pcl::Indices& inliers);

 protected:
  using pcl::PCLBase<PointT>::input_;
  using pcl::PCLBase<PointT>::indices_;
  using pcl::PCLBase<PointT>::initCompute;
  using pcl::PCLBase<PointT>::deinitCompute;
  /// \brief Class name used in messages.
  const std::string& getClassName() const { return class_name_; }

 private:
  /// \brief Applies edit to a copy of the parameters, then setParameters() (validated, space
  /// rebuilt).
  template <typename Edit>
  void editParameters(const Edit& edit) {
    HoughClassifierSettings p = parameters_;
    edit(p);
    setParameters(p);
  }
  /// \brief Recomputes voting_from_input_ from the mount and the input frame.
  void updateVotingTransform();

  HoughClassifierSettings parameters_;
  PlaneHoughSpace::Ptr space_;  // reused between calls unless a result still holds it
  LevelledPoints levelled_;     // reused between calls: no allocation or zeroing per frame
  Eigen::Affine3f voting_from_input_ =
      Eigen::Affine3f::Identity();  // derived from mount and input frame
  CloudFrame input_frame_ = CloudFrame::Sensor;
  std::optional<RobotRegion> roi_;
  VoteKernel kernel_ = VoteKernel::Auto;
  std::string class_name_ = "HoughPlaneClassifier";
};

}  // namespace pcl_terrain

#ifdef PCL_NO_PRECOMPILE
#include <pcl_terrain/hough/impl/hough_plane_classifier.hpp>
#endif
