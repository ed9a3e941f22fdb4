// Per-point truth: label layout, drivable bit, mixed and corrupted pixels, determinism, stepfield
// truth.
#include "sim_test_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

namespace pcl_terrain::sim {
namespace {

using test::cleanSensor;
using test::mount;
using test::render;

TEST(SimLabel, EverySurfaceKindHasItsOwnName) {
  // The names in the sidecars and label legends: one per kind, none the fallback.
  std::set<std::string> names;
  for (int k = 0; k <= static_cast<int>(SurfaceKind::CraterRim); ++k) {
    const std::string name = toString(static_cast<SurfaceKind>(k));
    EXPECT_NE(name, "unknown") << "kind " << k;
    names.insert(name);
  }
  EXPECT_EQ(names.size(), static_cast<std::size_t>(SurfaceKind::CraterRim) + 1);
  EXPECT_STREQ(toString(SurfaceKind::CraterRim), "crater_rim");
}

TEST(SimLabel, LayoutRoundTrips) {
  const std::uint32_t l = makeLabel(513, SurfaceKind::Post, true);
  EXPECT_EQ(labelInstance(l), 513u);
  EXPECT_EQ(labelKind(l), SurfaceKind::Post);
  EXPECT_TRUE(labelDrivable(l));
  EXPECT_FALSE(labelMixed(l));
  EXPECT_EQ(l, 513u | (9u << 16) | (1u << 24));  // the documented bit positions
  EXPECT_STREQ(toString(SurfaceKind::CraterRim), "crater_rim");
}

TEST(SimLabel, SameSeedSameCloudOtherSeedOtherNoise) {
  const auto a = render("rubble", {}, makeSensor("sr3000"), mount(0.45, 15), 42);
  const auto b = render("rubble", {}, makeSensor("sr3000"), mount(0.45, 15), 42);
  const auto c = render("rubble", {}, makeSensor("sr3000"), mount(0.45, 15), 43);
  ASSERT_EQ(a.robot_cloud.size(), b.robot_cloud.size());
  std::size_t differ = 0;
  for (std::size_t k = 0; k < a.robot_cloud.size(); ++k) {
    const auto &p = a.robot_cloud[k], &q = b.robot_cloud[k], &r = c.robot_cloud[k];
    ASSERT_EQ(p.label, q.label) << "pixel " << k;
    if (std::isfinite(p.x)) {
      ASSERT_EQ(p.x, q.x);
      ASSERT_EQ(p.y, q.y);
      ASSERT_EQ(p.z, q.z);
    } else {
      ASSERT_FALSE(std::isfinite(q.x));
    }
    if (std::isfinite(p.x) && std::isfinite(r.x) && p.x != r.x) ++differ;
  }
  EXPECT_GT(differ, a.robot_cloud.size() / 2);
  EXPECT_EQ(a.label.terrain_class, b.label.terrain_class);
}

TEST(SimLabel, FloorIsDrivableGroundWallIsNot) {
  const auto s = render("wall", {{"distance", "2.0"}}, cleanSensor("sr3000"), mount(0.45, 15), 1);
  std::size_t ground = 0, wall = 0;
  for (const auto& p : s.robot_cloud) {
    if (!std::isfinite(p.x)) continue;
    if (labelKind(p.label) == SurfaceKind::Ground) {
      ++ground;
      EXPECT_EQ(labelInstance(p.label), 1u);  // the first primitive
      EXPECT_TRUE(labelDrivable(p.label));
      EXPECT_NEAR(p.z, 0.0, 1e-3);
    } else {
      ASSERT_EQ(labelKind(p.label), SurfaceKind::Wall);
      ++wall;
      EXPECT_EQ(labelInstance(p.label), 2u);
      EXPECT_FALSE(labelDrivable(p.label));
    }
  }
  EXPECT_GT(ground, 3000u);
  EXPECT_GT(wall, 3000u);
}

TEST(SimLabel, StepTopsDrivableOnlyUpToMaxStep) {
  for (auto [height, drivable] : {std::pair{"0.1", true}, std::pair{"0.3", false}}) {
    const auto s = render("plateau", {{"height", height}, {"distance", "1.0"}},
                          cleanSensor("sr3000"), mount(0.45, 15), 1);
    std::size_t top = 0;
    for (const auto& p : s.robot_cloud)
      if (std::isfinite(p.x) && labelKind(p.label) == SurfaceKind::Platform &&
          std::abs(p.z - std::stod(height)) < 1e-3) {
        ++top;
        ASSERT_EQ(labelDrivable(p.label), drivable) << "plateau " << height;
      }
    EXPECT_GT(top, 1000u) << height;
  }
}

TEST(SimLabel, RampDrivableUpTo35Degrees) {
  for (auto [angle, drivable] : {std::pair{"20", true}, std::pair{"40", false}}) {
    const auto s = render("ramp", {{"angle", angle}, {"distance", "1.0"}, {"roughness", "0"}},
                          cleanSensor("sr3000"), mount(0.45, 15), 1);
    std::size_t n = 0;
    for (const auto& p : s.robot_cloud)
      if (std::isfinite(p.x) && labelKind(p.label) == SurfaceKind::Ramp) {
        ++n;
        ASSERT_EQ(labelDrivable(p.label), drivable) << "ramp " << angle;
        // on the ramp plane, robot frame (floor at z = 0): z = (x - 1) tan(angle)
        ASSERT_NEAR(p.z, (p.x - 1.0) * std::tan(std::stod(angle) * M_PI / 180), 2e-3);
      }
    EXPECT_GT(n, 2000u) << angle;
  }
}

TEST(SimLabel, MixedPixelsOnlyAtDepthEdges) {
  const auto flat =
      render("lab_floor", {{"background", "0"}}, makeSensor("sr3000"), mount(0.45, 15), 3);
  for (const auto& p : flat.robot_cloud) ASSERT_FALSE(labelMixed(p.label));
  const auto edges = render("boxes", {}, makeSensor("sr3000"), mount(0.45, 15), 3);
  std::size_t mixed = 0;
  for (const auto& p : edges.robot_cloud)
    if (labelMixed(p.label)) {
      ++mixed;
      EXPECT_EQ(labelInstance(p.label), 0u);
      EXPECT_EQ(labelKind(p.label), SurfaceKind::None);
    }
  EXPECT_GT(mixed, 20u);
  EXPECT_LT(mixed, edges.robot_cloud.size() / 10);
}

TEST(SimLabel, SunlightCorruptsTheRequestedShare) {
  SensorModel s = makeSensor("sr3000");
  s.sunlight = 0.3;
  const auto snap = render("lab_floor", {}, s, mount(0.45, 15), 5);
  std::size_t bad = 0;
  for (const auto& p : snap.robot_cloud) bad += labelCorrupted(p.label) ? 1 : 0;
  EXPECT_NEAR(static_cast<double>(bad) / snap.robot_cloud.size(), 0.3, 0.02);
}

TEST(SimLabel, StepfieldPostTopsMatchTheGroundTruthHeights) {
  const Scene scene = makeScene("stepfield", {{"grid_angle", "17"}, {"distance", "0.9"}}, 21);
  ASSERT_EQ(scene.stepfields.size(), 1u);
  const Stepfield& f = scene.stepfields[0];
  EXPECT_EQ(f.nx, 32);
  EXPECT_FLOAT_EQ(f.cell, 0.09f);
  EXPECT_NEAR(f.yaw, 17 * M_PI / 180, 1e-6);
  for (float h : f.heights) {
    bool level = false;
    for (float l : {0.05f, 0.1f, 0.2f, 0.3f, 0.4f}) level |= std::abs(h - l) < 1e-6f;
    ASSERT_TRUE(level) << h;
  }
  // cellAt / cellCentre round trip
  for (int i = 0; i < f.nx; i += 5)
    for (int j = 0; j < f.ny; j += 3) {
      const auto c = f.cellCentre(i, j);
      const auto ij = f.cellAt(c.x(), c.y());
      ASSERT_TRUE(ij.has_value());
      EXPECT_EQ(ij->first, i);
      EXPECT_EQ(ij->second, j);
    }
  const SensorMount m = mount(0.6, 35);
  const Snapshot s = Simulator(cleanSensor("sr3000")).render(scene, m, RobotPose{}, 21);
  std::size_t tops = 0, outer = 0;
  for (const auto& p : s.robot_cloud) {
    if (!std::isfinite(p.x) || labelKind(p.label) != SurfaceKind::Post) continue;
    const float wz = p.z;  // world z: the robot frame's floor is the world's, pose at the origin
    // grid-local coordinates, to keep away from the ambiguous shared cell borders
    const float c = std::cos(f.yaw), sn = std::sin(f.yaw);
    const float lx = c * (p.x - f.origin.x()) + sn * (p.y - f.origin.y());
    const float ly = -sn * (p.x - f.origin.x()) + c * (p.y - f.origin.y());
    const auto ij = f.cellAt(p.x, p.y);
    if (!ij) {  // the outer side faces lie on the grid's border
      ++outer;
      EXPECT_TRUE(std::abs(lx) < 1e-3f || std::abs(ly) < 1e-3f ||
                  std::abs(lx - f.nx * f.cell) < 1e-3f || std::abs(ly - f.ny * f.cell) < 1e-3f)
          << lx << " " << ly;
      continue;
    }
    const float fx = lx / f.cell - std::floor(lx / f.cell),
                fy = ly / f.cell - std::floor(ly / f.cell);
    const bool interior = fx > 0.03f && fx < 0.97f && fy > 0.03f && fy < 0.97f;
    const float h = f.height(ij->first, ij->second);
    if (interior && std::abs(wz - h) < 1e-3f) {
      ++tops;
      const bool drivable = h <= 0.2f && f.maxNeighbourStep(ij->first, ij->second) <= 0.2f;
      EXPECT_EQ(labelDrivable(p.label), drivable);
    } else if (interior) {
      ADD_FAILURE() << "a point inside cell " << ij->first << "," << ij->second << " at z " << wz
                    << " is not on its top " << h;
    } else {
      EXPECT_LT(wz, f.maxHeight() +
                        1e-3f);  // a side face (of this post or its neighbour at the shared edge)
    }
  }
  EXPECT_GT(tops, 3000u);
  EXPECT_GT(outer, 0u);  // rotated 17 deg, the grid's left border faces the sensor
  // Robot-frame truth for a robot turned and moved
  const RobotPose pose{0.3f, -0.2f, 0.f, 0.25f};
  const Stepfield r = stepfieldInRobotFrame(f, pose);
  const auto c_world = f.cellCentre(4, 7);
  const auto c_robot = r.cellCentre(4, 7);
  const float cy = std::cos(pose.yaw), sy = std::sin(pose.yaw);
  EXPECT_NEAR(c_robot.x(), cy * (c_world.x() - pose.x) + sy * (c_world.y() - pose.y), 1e-5);
  EXPECT_NEAR(c_robot.y(), -sy * (c_world.x() - pose.x) + cy * (c_world.y() - pose.y), 1e-5);
}

}  // namespace
}  // namespace pcl_terrain::sim
