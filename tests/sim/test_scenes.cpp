// Scene library: parameters, bad input, and the class each canonical view gets from its geometry.
#include "sim_test_util.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace pcl_terrain::sim {
namespace {

using test::mount;
using test::render;

TEST(SimScenes, EveryKindBuildsAndRenders) {
  const Simulator sim(makeSensor("usarsim_tof"));
  for (const auto& k : sceneKinds()) {
    const Scene s = makeScene(k.name, {}, 1);
    EXPECT_EQ(s.name, k.name);
    EXPECT_FALSE(s.primitives.empty()) << k.name;
    const Snapshot snap = sim.render(s, mount(0.45, 15), s.nominal_pose, 1);
    EXPECT_TRUE(snap.label.valid) << k.name;
  }
  EXPECT_GE(sceneKinds().size(), 21u);
}

TEST(SimScenes, BadParametersNameTheItem) {
  auto message = [](const std::string& scene, std::map<std::string, std::string> p) {
    try {
      makeScene(scene, p, 1);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("volcano", {}).find("unknown scene 'volcano'"), std::string::npos);
  EXPECT_NE(message("ramp", {{"slant", "3"}}).find("unknown parameter 'slant'"), std::string::npos);
  EXPECT_NE(message("ramp", {{"width", "-2"}}).find("'width'"), std::string::npos);
  EXPECT_NE(message("ramp", {{"angle", "abc"}}).find("not a number"), std::string::npos);
  EXPECT_NE(message("stepfield", {{"levels", "0.1,-0.2"}}).find("'levels'"), std::string::npos);
  EXPECT_NE(message("stepfield", {{"cell", "0"}}).find("'cell'"), std::string::npos);
}

struct Case {
  const char* scene;
  std::map<std::string, std::string> params;
  TerrainClass expected;
  bool passable;
};

TEST(SimScenes, CanonicalViewsGetTheirClassFromGeometry) {
  const std::vector<Case> cases = {
      {"lab_floor", {}, TerrainClass::Floor, true},
      {"grass", {}, TerrainClass::Floor, true},
      {"wall", {}, TerrainClass::Obstacle, false},
      {"wall", {{"distance", "5"}}, TerrainClass::Floor, true},  // beyond the 4 m look-ahead
      {"boxes", {}, TerrainClass::Obstacle, false},
      {"bush", {}, TerrainClass::Obstacle, false},
      {"ramp", {{"angle", "20"}, {"distance", "0.6"}}, TerrainClass::Ramp, true},
      {"ramp", {{"angle", "40"}, {"distance", "0.6"}}, TerrainClass::Ramp, false},
      {"plateau", {{"height", "0.1"}, {"distance", "0.6"}}, TerrainClass::Plateau, true},
      {"plateau", {{"height", "0.3"}, {"distance", "0.6"}}, TerrainClass::Plateau, false},
      {"canyon", {{"height", "0.15"}, {"distance", "0.6"}}, TerrainClass::Canyon, true},
      {"stepfield", {}, TerrainClass::Obstacle, false},
      {"regolith", {}, TerrainClass::Floor, true},
      {"rocks", {}, TerrainClass::Obstacle, false},
      // Rocks whose tops stand at most 0.2 m (half the radius) are driven over, however many.
      {"rocks", {{"max_radius", "0.4"}, {"count", "60"}}, TerrainClass::Floor, true},
      {"rocks", {{"max_radius", "1.2"}, {"count", "60"}}, TerrainClass::Obstacle, false},
  };
  for (const auto& c : cases) {
    const Snapshot s = render(c.scene, c.params, makeSensor("sr3000"), mount(0.45, 15), 7);
    ASSERT_TRUE(s.label.valid) << c.scene;
    EXPECT_EQ(s.label.terrain_class, c.expected)
        << c.scene << " got " << toString(s.label.terrain_class) << " dominant "
        << s.label.dominant_share << " obstacle " << s.label.obstacle_share << " seed 7";
    EXPECT_EQ(s.label.passable, c.passable) << c.scene;
  }
}

TEST(SimScenes, PlanetaryTerrainsGiveSeed001sPointCounts) {
  // The planetary model is calibrated to seed 001's Table 1 (median points per snapshot: A 814,
  // B 1,724, C 1,567) with usarsim_tof mounted 0.45 m up, 2 deg down (samples/datasets/
  // planetary.json). Twelve snapshots each, as in the seed, poses drawn as the dataset runner
  // draws them; the medians must stay within 12 %, and B and C must stay mostly not drivable.
  const Simulator sim(makeSensor("usarsim_tof"));
  const struct {
    const char* scene;
    double seed_median;
  } terrains[] = {{"regolith", 814}, {"rocks", 1724}, {"crater_rim", 1567}};
  for (const auto& t : terrains) {
    std::vector<double> points;
    int drivable = 0;
    for (std::uint64_t i = 0; i < 12; ++i) {
      const Scene scene = makeScene(t.scene, {}, 100 + i);
      const Snapshot snap =
          sim.render(scene, mount(0.45, 2), samplePose(scene.pose_range, 31, i), 100 + i);
      const auto returns = std::count_if(snap.robot_cloud.begin(), snap.robot_cloud.end(),
                                         [](const auto& p) { return std::isfinite(p.z); });
      points.push_back(static_cast<double>(returns));
      drivable += snap.label.passable;
    }
    std::nth_element(points.begin(), points.begin() + 6, points.end());
    const double upper = points[6];
    const double lower = *std::max_element(points.begin(), points.begin() + 6);
    const double median = 0.5 * (lower + upper);
    EXPECT_NEAR(median, t.seed_median, 0.12 * t.seed_median) << t.scene;
    if (std::string(t.scene) == "regolith")
      EXPECT_EQ(drivable, 12);
    else
      EXPECT_LE(drivable, 3) << t.scene << ": the seed's truth calls it an obstacle";
  }
}

TEST(SimScenes, PoseSamplingIsDeterministicAndInRange) {
  const Scene s = makeScene("grass", {}, 1);
  for (std::uint64_t i = 0; i < 50; ++i) {
    const RobotPose a = samplePose(s.pose_range, 9, i), b = samplePose(s.pose_range, 9, i);
    EXPECT_EQ(a.x, b.x);
    EXPECT_EQ(a.yaw, b.yaw);
    EXPECT_GE(a.x, s.pose_range.x_min);
    EXPECT_LE(a.x, s.pose_range.x_max);
    EXPECT_GE(a.yaw, s.pose_range.yaw_min);
    EXPECT_LE(a.yaw, s.pose_range.yaw_max);
  }
}

}  // namespace
}  // namespace pcl_terrain::sim
