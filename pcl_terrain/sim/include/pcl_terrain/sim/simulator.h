#pragma once
/// \file simulator.h
/// \brief Ray-casts a sensor mounted on a robot into a scene: organised, labelled clouds.

#include <pcl_terrain/sim/scene.h>
#include <pcl_terrain/sim/scene_label.h>
#include <pcl_terrain/sim/sensor_model.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cstdint>

namespace pcl_terrain::sim {

/// \brief Where the sensor sits on the robot (REP-103; pitch positive looks down).
///
/// robot frame (as the classifier uses it): levelled, x forward, y left, z up, origin at the sensor;
/// p_robot = Ry(pitch) * Rx(roll) * p_sensor. The ground under the robot is z = -height there.
struct Mount {
  double height = 0.45;  ///< \brief sensor height above the robot's ground [m]
  double pitch = 0.0;    ///< \brief [rad], positive looks down
  double roll = 0.0;     ///< \brief [rad]
  double forward = 0.0;  ///< \brief sensor ahead of the robot's reference point [m]
  /// \brief Throws std::invalid_argument if height <= 0 or |pitch|, |roll| >= 90 deg.
  void validate() const;
};

/// \brief One simulated frame.
struct Snapshot {
  pcl::PointCloud<pcl::PointXYZL> sensor_cloud;  ///< \brief organised, sensor frame, NaN = no return
  pcl::PointCloud<pcl::PointXYZL> robot_cloud;   ///< \brief same pixels in the robot frame
  SceneLabel label;                              ///< \brief scene class computed from the visible geometry
  double time_ms = 0.0;                          ///< \brief simulation time [ms]
};

/// \brief Renders snapshots. Deterministic: same scene, sensor, mount, pose and seed -> same clouds.
class Simulator {
 public:
  /// \brief A simulator for one sensor; throws std::invalid_argument if the sensor is impossible.
  explicit Simulator(const SensorModel& sensor);
  /// \brief Robot limits used for the drivable bit and the scene label.
  void setLimits(const RobotLimits& limits) { limits_ = limits; }
  /// \brief Rules of the scene label.
  void setLabelRules(const SceneLabelRules& rules) { rules_ = rules; }
  /// \brief The sensor.
  const SensorModel& sensor() const { return sensor_; }

  /// \brief Renders one frame; throws std::invalid_argument if the mount is impossible.
  Snapshot render(const Scene& scene, const Mount& mount, const RobotPose& pose, std::uint64_t seed) const;

 private:
  SensorModel sensor_;
  RobotLimits limits_;
  SceneLabelRules rules_;
  std::vector<float> dirs_;  ///< unit ray directions in the sensor frame, xyz per pixel
};

}  // namespace pcl_terrain::sim
