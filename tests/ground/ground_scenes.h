#pragma once
// Synthetic 360-degree LiDAR scans with known ground, for the HoughGroundSegmentation tests and
// benchmark: scenes of the simulator's primitives, rendered with its lidar64 sensor.
#include <pcl_terrain/common/enum_names.h>
#include <pcl_terrain/sim/scene.h>
#include <pcl_terrain/sim/sensor_model.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cstdint>
#include <string>
#include <vector>

namespace pcl_terrain::test {

/// The scenes (robot at the origin facing +x, world z up, the robot's ground at z = 0).
enum class GroundScene {
  Flat,   ///< level ground, a few buildings far away
  Slope,  ///< level, then an 8 deg hill from x = 12 m
  /// a road 8 m wide crowned by 0.12 m, 0.15 m curbs and sidewalks, a verge, buildings
  CrownedRoad,
  Ramp,          ///< a 10 deg ramp from x = 10 m up to a 0.87 m plateau
  Walls,         ///< walls along both sides and one ahead
  Cars,          ///< parked cars on level ground
  Vegetation,    ///< grass with bushes and trees
  NegativeStep,  ///< the ground drops by 0.5 m at x = 15 m
  Street  ///< a KITTI-like street: crowned road, curbs, buildings, cars, trees (the benchmark scan)
};

/// The scenes' names, for toString() (test names and messages).
constexpr auto enumNameTable(GroundScene) {
  return makeEnumNames<GroundScene>("ground scene", "?",
                                    {"flat", "slope", "crowned_road", "ramp", "walls", "cars",
                                     "vegetation", "negative_step", "street"});
}
using pcl_terrain::toString;

/// Builds a scene; random parts (cars, bushes, trees) are drawn from seed.
sim::Scene makeGroundScene(GroundScene scene, std::uint64_t seed);

/// True for the surface kinds that are ground: ground, ramp, platform (curbs, sidewalks, plateaus).
bool isGroundKind(std::uint32_t sim_label);

/// One rendered scan: the organised sensor-frame cloud and per point 1 ground, 0 not, 255 no
/// return.
struct LabelledScan {
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud;
  std::vector<std::uint8_t> truth;
  std::vector<std::uint32_t> labels;  // the simulator's labels (sim/label.h)
};

/// The lidar64 sensor (HDL-64E-like); columns sets the azimuth steps (1800 by default).
sim::SensorModel lidar64(int columns = 1800);

/// Renders scene with the sensor height [m] above the robot's ground, pitched and rolled [deg].
LabelledScan renderScan(const sim::Scene& scene, const sim::SensorModel& sensor, double height,
                        double pitch_deg, double roll_deg, std::uint64_t seed);

}  // namespace pcl_terrain::test
