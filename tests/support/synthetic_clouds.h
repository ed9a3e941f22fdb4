#pragma once
// Synthetic range frames for tests and benchmarks: a pinhole range sensor ray-marched against a
// heightfield z = h(x, y). Everything is in metres, REP-103 axes (x forward, y left, z up); the
// robot frame used here has its origin at the sensor, levelled. Deterministic for a seed.
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cstdint>
#include <functional>

namespace pcl_terrain::synthetic {

/// Ground height [m] in the robot frame at (x, y); the sensor is at the origin.
using HeightField = std::function<float(float x, float y)>;

struct SensorSpec {
  int width = 176, height = 144;  // pixels (SR-3000)
  double hfov_deg = 47.0, vfov_deg = 39.0;
  double min_range = 0.6, max_range = 7.5;  // [m]
  double pitch_deg = 20.0;                  // REP-103 pitch, positive = looking down
  double roll_deg = 0.0;
  double noise_sigma = 0.0;  // range noise at 1 m [m], grows linearly with range
  double dropout = 0.0;      // probability of a NaN pixel
};

/// Organised cloud of sensor.width x sensor.height, NaN where a ray hits nothing in range.
/// If sensor_frame is true the points are returned in the (tilted) sensor frame.
pcl::PointCloud<pcl::PointXYZ> renderHeightField(const HeightField& terrain,
                                                 const SensorSpec& sensor, std::uint32_t seed,
                                                 bool sensor_frame = false);

// Scenes (sensor at height h above the robot's floor; features start at x0 ahead).
HeightField floorScene(float h);
HeightField rampScene(float h, float x0, float angle_deg);  // angle > 0 rises ahead
HeightField stepScene(float h, float x0, float step);       // step > 0 plateau, < 0 canyon
HeightField wallScene(float h, float x0);                   // a 3 m wall at x0
HeightField clutterScene(float h, std::uint32_t seed);      // random boxes 0.1-0.8 m over the floor

/// Random unorganised cloud of n points uniformly in a box [m].
pcl::PointCloud<pcl::PointXYZ> randomCloud(std::size_t n, std::uint32_t seed, float extent = 3.f);

}  // namespace pcl_terrain::synthetic
