#pragma once
// Synthetic random stepfields for the stepfield tests and the Table I evaluation: square posts on
// a rotated, offset grid with known heights over a floor at z = 0 (robot frame, REP-103, metres),
// sampled either densely (tops and visible sides, with occlusion-like holes) or through a
// SR-3000-like range sensor ray-marched by tests/support (organised, sensor frame).
// Deterministic for a seed.
#include <pcl_terrain/stepfield/grid_pose.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cmath>
#include <cstdint>
#include <vector>

namespace pcl_terrain::stepfield_test {

/// Degrees to radians (shared: the test files are compiled together in a unity build).
inline constexpr double kDeg = M_PI / 180.0;

/// One patch of posts: cells (a, b) with a in [a0, a0 + na), b in [b0, b0 + nb) of `grid`,
/// clipped to the axis-aligned box [x_min, x_max) x [y_min, y_max).
struct Patch {
  GridPose grid;
  int a0 = -30, b0 = -30, na = 60, nb = 60;
  double x_min = -1e9, x_max = 1e9, y_min = -1e9, y_max = 1e9;
  std::vector<double> heights;  // post heights above the floor [m], index (a - a0) * nb + (b - b0)
};

struct Scene {
  std::vector<Patch> patches;  // the first patch whose box holds (x, y) decides
  /// True post height at (x, y) [m], 0 on the floor outside every patch.
  double heightAt(double x, double y) const;
  /// Index of the patch holding (x, y), -1 on the floor.
  int patchAt(double x, double y) const;
};

/// Random post heights for a patch from levels with the given probabilities.
void fillRandomHeights(Patch& patch, std::uint32_t seed, const std::vector<double>& levels,
                       const std::vector<double>& probabilities);
/// Seed-like default: Red stepfield levels 50..400 mm, lower ones more frequent.
void fillRandomHeights(Patch& patch, std::uint32_t seed);
/// A scene of one patch of posts on grid (the default extent) with the seed-like random heights.
Scene onePatchScene(const GridPose& grid, std::uint32_t seed);

struct DenseSampling {
  double spacing = 0.004;     // lattice step of the top samples [m]
  double noise = 0.002;       // Gaussian height noise [m]
  int holes = 12;             // occlusion-like holes (discs with no points)
  double hole_radius = 0.05;  // [m]
  double x_min = 0.2, x_max = 1.4, y_min = -0.6, y_max = 0.6;  // sampled box [m]
};
/// Unorganised cloud on the tops of the posts (and the floor) plus their vertical sides.
pcl::PointCloud<pcl::PointXYZ> sampleDense(const Scene& scene, const DenseSampling& s,
                                           std::uint32_t seed);

struct SensorSetup {
  double sensor_height = 0.75;     // above the floor [m]
  double pitch_deg = 45.0;         // looking down [deg]
  double roll_deg = 0.0;           // [deg]
  double noise_sigma = 0.005;      // range noise at 1 m, grows with range (relative) [m/m]
  double mixed_probability = 0.5;  // chance that a pixel at a depth jump becomes a mixed pixel
};
/// Organised 176 x 144 cloud in the sensor frame (origin at the sensor, tilted by pitch/roll),
/// with mixed pixels blended across depth jumps. The robot frame is levelled with its origin at
/// the sensor, the floor at z = -sensor_height.
pcl::PointCloud<pcl::PointXYZ> renderSensorView(const Scene& scene, const SensorSetup& s,
                                                std::uint32_t seed,
                                                std::vector<int>* mixed = nullptr);

}  // namespace pcl_terrain::stepfield_test
