#pragma once
/// \file simulator.h
/// \brief Ray-casts a sensor mounted on a robot into a scene: organised, labelled clouds.

#include <pcl_terrain/common/sensor_mount.h>
#include <pcl_terrain/sim/scene.h>
#include <pcl_terrain/sim/scene_label.h>
#include <pcl_terrain/sim/sensor_model.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cstdint>

namespace pcl_terrain::sim {

/// \brief One simulated frame.
struct Snapshot {
  pcl::PointCloud<pcl::PointXYZL>
      sensor_cloud;  ///< \brief organised, sensor frame, NaN = no return
  pcl::PointCloud<pcl::PointXYZL>
      robot_cloud;       ///< \brief same pixels in the robot frame (floor at z = 0)
  SceneLabel label;      ///< \brief scene class computed from the visible geometry
  double time_ms = 0.0;  ///< \brief simulation time [ms]
};

/// \brief Renders snapshots. Deterministic: same scene, sensor, mount, pose and seed -> same
/// clouds.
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

  /// \brief Renders one frame; throws std::invalid_argument if the mount is impossible or puts the
  /// sensor at or below the robot's floor.
  Snapshot render(const Scene& scene, const SensorMount& mount, const RobotPose& pose,
                  std::uint64_t seed) const;

 private:
  SensorModel sensor_;
  RobotLimits limits_;
  SceneLabelRules rules_;
  std::vector<float> dirs_;  ///< unit ray directions in the sensor frame, xyz per pixel
};

}  // namespace pcl_terrain::sim
