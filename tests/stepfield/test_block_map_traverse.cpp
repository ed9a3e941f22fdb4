// Issue #6 traverse: a simulated robot (sim module, SR-3000 0.75 m up, pitched 40 deg down) drives
// over a random stepfield in 21 frames with known motion; every frame goes through
// BlockTerrainExtractor and BlockTerrainMap. The truth is the sim's stepfield and the robot poses.
#include <pcl_terrain/sim/scene_library.h>
#include <pcl_terrain/sim/simulator.h>
#include <pcl_terrain/stepfield/block_terrain_extractor.h>
#include <pcl_terrain/stepfield/block_terrain_map.h>

#include <pcl/common/io.h>
#include <pcl/console/print.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <random>

using namespace pcl_terrain;

namespace block_traverse_test {

constexpr double kDeg = M_PI / 180.0;
constexpr double kCell = 0.09;              // [m] the stepfield's post width
constexpr double kHeightTolerance = 0.025;  // [m] half the smallest level gap (50 mm)

PlanarPose toPlanar(const sim::RobotPose& p) {
  return {p.x, p.y, p.yaw};
}

/// True height of the ground at world (x, y) [m]: the post there, or the floor (0) off the field.
double trueHeight(const sim::Stepfield& field, const Eigen::Vector2d& world) {
  const auto cell = field.cellAt(static_cast<float>(world.x()), static_cast<float>(world.y()));
  return cell ? field.height(cell->first, cell->second) : 0.0;
}

}  // namespace block_traverse_test

using namespace block_traverse_test;

/// One traverse: the scene and motion seed, and the grid angle [deg] (near 0 the found grid angle
/// wraps between 0 and 90 deg as the robot yaws, which the quarter-turn search must absorb).
/// offset: the field's lateral offset [m] (the sim turns the field about its right-hand near
/// corner, so at larger angles it must be moved right to stay under the robot's path).
/// climb: the robot stands on the post under its reference point (ground z jumps by up to 0.4 m
/// between frames, so every frame's heights are offset and the match's height offset must undo it).
struct Traverse {
  std::uint64_t seed;
  const char* grid_angle_deg;
  const char* offset = "0.02";
  bool climb = false;
};

class BlockTerrainMapTraverse : public ::testing::TestWithParam<Traverse> {};

TEST_P(BlockTerrainMapTraverse, SimulatedRobotOverARandomStepfield) {
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
  const std::uint64_t seed = GetParam().seed;
  const sim::Scene scene = sim::makeScene("stepfield",
                                          {{"grid_angle", GetParam().grid_angle_deg},
                                           {"distance", "0.3"},
                                           {"nx", "40"},
                                           {"ny", "24"},
                                           {"offset", GetParam().offset}},
                                          seed);
  const sim::Stepfield& field = scene.stepfields.at(0);
  const sim::Simulator simulator(sim::makeSensor("sr3000"));
  SensorMount mount;
  mount.height = 0.75;
  mount.pitch = 40.0 * kDeg;
  BlockExtractionSettings settings;
  settings.mount = mount;
  const BlockTerrainExtractor extractor(settings);
  BlockTerrainMap map;

  // Per step 1 to 1.7 cells forward, up to 3 deg of yaw either way, a little sideways drift.
  std::mt19937 rng(static_cast<std::uint32_t>(seed));
  std::uniform_real_distribution<double> forward(0.09, 0.15), yaw(-3.0 * kDeg, 3.0 * kDeg),
      side(-0.01, 0.01);
  sim::RobotPose pose;  // on the floor (z = 0), the field's near edge 0.3 m ahead
  const int frames = 21;
  PlanarPose first, last_known;
  double first_z = 0.0;  // map heights are above the first frame's ground [m]
  int merged = 0;
  double worst_step_m = 0, worst_step_deg = 0;
  for (int f = 0; f < frames; ++f) {
    if (f > 0) {
      const PlanarPose step{forward(rng), side(rng), yaw(rng)};
      const PlanarPose next = toPlanar(pose).compose(step);
      pose.x = static_cast<float>(next.x);
      pose.y = static_cast<float>(next.y);
      pose.yaw = static_cast<float>(next.yaw);
      if (GetParam().climb) pose.z = static_cast<float>(trueHeight(field, {next.x, next.y}));
    }
    const sim::Snapshot snap = simulator.render(scene, mount, pose, seed * 7919 + f);
    auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    pcl::copyPointCloud(snap.sensor_cloud, *cloud);
    const BlockExtraction ex = extractor.extract(cloud);
    ASSERT_TRUE(ex.found()) << "frame " << f << ": " << ex.reason;
    const PlanarPose truth = toPlanar(pose);
    const MapUpdate u = map.update(ex.blocks, ex.grids.at(0).pose);
    if (f == 0) {
      ASSERT_EQ(u.status, MapUpdateStatus::Initialised);
      first = last_known = truth;
      first_z = pose.z;
      continue;
    }
    std::printf("frame %2d: %-9s blocks %3zu overlap %3zu score %.4f margin %.4f", f,
                toString(u.status), ex.blocks.size(), u.match.overlap, u.match.score,
                u.match.margin);
    EXPECT_EQ(u.status, MapUpdateStatus::Merged) << "frame " << f;
    if (!u.motion_known) {
      std::printf("\n");
      continue;
    }
    ++merged;
    // Motion since the last frame with a known pose, against the true one.
    const PlanarPose true_motion = last_known.inverse().compose(truth);
    const double err_m = std::hypot(u.motion.x - true_motion.x, u.motion.y - true_motion.y);
    const double err_deg = std::abs(wrapAngle(u.motion.yaw - true_motion.yaw)) / kDeg;
    std::printf(" motion err %.1f mm %.2f deg\n", err_m * 1000, err_deg);
    EXPECT_LT(err_m, kCell) << "frame " << f;
    EXPECT_LT(err_deg, 2.0) << "frame " << f;
    worst_step_m = std::max(worst_step_m, err_m);
    worst_step_deg = std::max(worst_step_deg, err_deg);
    last_known = truth;
  }
  EXPECT_GE(merged, frames - 2);

  // End pose in the map frame (the first frame's robot frame) against the truth: no drift.
  const PlanarPose true_end = first.inverse().compose(last_known);
  const double drift_m = std::hypot(map.pose().x - true_end.x, map.pose().y - true_end.y);
  const double drift_deg = std::abs(wrapAngle(map.pose().yaw - true_end.yaw)) / kDeg;
  EXPECT_LT(drift_m, kCell);
  EXPECT_LT(drift_deg, 2.0);

  // Every mapped block against the ground truth under its centre (map frame -> world via the
  // first pose), and the ground under the robot still in the map.
  std::size_t correct = 0, under_robot = 0;
  const std::vector<MapBlock> blocks = map.blocksInMapFrame();
  double sum_err = 0.0, max_err = 0.0;
  for (const MapBlock& b : blocks) {
    const double err =
        std::abs(b.block.height - trueHeight(field, first.apply(b.block.centre)) + first_z);
    correct += err <= kHeightTolerance;
    sum_err += err;
    max_err = std::max(max_err, err);
  }
  for (const MapBlock& b : map.blocksInRobotFrame())
    under_robot += std::abs(b.block.centre.x()) < 0.2 && std::abs(b.block.centre.y()) < 0.2;
  const double rate = blocks.empty() ? 0.0 : double(correct) / blocks.size();
  std::printf(
      "merged %d / %d; worst step error %.1f mm %.2f deg; drift %.1f mm %.2f deg; %zu / %zu blocks "
      "within %.0f mm "
      "(%.1f%%, mean |error| %.1f mm, max %.1f mm); %zu under the robot\n",
      merged, frames - 1, worst_step_m * 1000, worst_step_deg, drift_m * 1000, drift_deg, correct,
      blocks.size(), kHeightTolerance * 1000, 100 * rate,
      blocks.empty() ? 0.0 : 1000 * sum_err / blocks.size(), 1000 * max_err, under_robot);
  EXPECT_GE(rate, 0.95);
  EXPECT_GT(blocks.size(), 100u);  // 13-25 blocks a frame, about 1.2 new cells of depth a step
  EXPECT_GT(under_robot, 0u);
}

INSTANTIATE_TEST_SUITE_P(
    Seeds, BlockTerrainMapTraverse,
    ::testing::Values(Traverse{6, "17"}, Traverse{7, "1.5"}, Traverse{8, "-10"},
                      Traverse{9, "25", "-0.6", true}, Traverse{100, "-20", "0.4", false},
                      Traverse{101, "-14", "0.3", true}, Traverse{102, "-7", "0.1", false},
                      Traverse{103, "-3", "0.02", true}, Traverse{104, "0", "0.02", false},
                      Traverse{105, "4", "0.0", true}, Traverse{106, "8", "-0.1", false},
                      Traverse{107, "12", "-0.25", true}, Traverse{108, "19", "-0.45", false},
                      Traverse{109, "22", "-0.5", true}, Traverse{110, "-25", "0.6", false},
                      Traverse{111, "30", "-0.7", true}),
    [](const ::testing::TestParamInfo<Traverse>& info) {
      return "seed" + std::to_string(info.param.seed) + (info.param.climb ? "_climbing" : "");
    });
