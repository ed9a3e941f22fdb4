#pragma once
// Drives for the TraversabilityMap tests, benchmark and measurements: simulated lidar64 scans of a
// scene at known robot poses, with the scene's exact ground heights and obstacle tops as truth.
#include <pcl_terrain/common/sensor_mount.h>
#include <pcl_terrain/ground/ground_segmenter.h>
#include <pcl_terrain/sim/scene.h>
#include <pcl_terrain/sim/sensor_model.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Geometry>

#include <cstdint>
#include <vector>

namespace pcl_terrain::test {

/// One scan of a drive: sensor-frame points, true ground labels (1 ground, 0 not) and the pose.
struct DriveScan {
  pcl::PointCloud<pcl::PointXYZ> cloud;  // organised, sensor frame, NaN = no return
  std::vector<std::uint8_t> labels;      // 1 where the ray hit a ground-kind surface
  Eigen::Isometry3d map_from_sensor = Eigen::Isometry3d::Identity();
};

/// Renders scene from the robot pose with the sensor at mount (robot frame: the robot's ground at
/// z = 0, its attitude in the mount's pitch and roll); map_from_sensor = pose * robot_from_sensor.
DriveScan renderAt(const sim::Scene& scene, const sim::SensorModel& sensor,
                   const sim::RobotPose& pose, const SensorMount& mount, std::uint64_t seed);
/// The same with a level sensor height [m] above the robot's ground.
DriveScan renderAt(const sim::Scene& scene, const sim::SensorModel& sensor,
                   const sim::RobotPose& pose, double height, std::uint64_t seed);

/// GroundSegmenter's labels (1 ground, the cloud's order) of one sensor-frame cloud.
std::vector<std::uint8_t> segmentedLabels(GroundSegmenter& segmenter,
                                          const pcl::PointCloud<pcl::PointXYZ>& cloud);

/// The q-quantile of v (the element at rank q * size), NaN for an empty v.
double quantile(std::vector<float> v, double q);

/// The exact height of the scene's highest ground-kind surface at (x, y) [m] (a vertical ray),
/// NaN where there is none.
float truthGround(const sim::Scene& scene, float x, float y);

/// Height above truthGround of the highest solid non-ground surface (walls, cars, trunks, boxes;
/// not vegetation scatter, which the scenes only have as canopies and bushes) at (x, y) [m]; NaN
/// where none (the scenes have no solid overhangs).
float truthObstacle(const sim::Scene& scene, float x, float y);

}  // namespace pcl_terrain::test
