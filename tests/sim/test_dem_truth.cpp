// The DEM truth rule (docs/DEM.md): placement on the footprint, the class of the corridor ahead.
#include "dem_test_util.h"

#include <pcl_terrain/sim/dem_truth.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace {

using namespace pcl_terrain;
using namespace pcl_terrain::sim;
using namespace pcl_terrain::sim::test;

constexpr double kDeg = M_PI / 180.0;

DemTruth truthAt(const HeightField& f, double x = 0, double y = 0, double yaw = 0) {
  const DemRobot robot;
  const DemPlacement p = placeRobot(f, x, y, yaw, robot);
  EXPECT_TRUE(p.valid) << p.reason;
  return demTruth(f, p.pose, robot);
}

TEST(DemTruth, PlaneIsFloor) {
  const DemTruth t = truthAt(*makeDem([](double, double) { return 0.4; }));
  ASSERT_TRUE(t.valid) << t.reason;
  EXPECT_EQ(t.kind, DemKind::Floor);
  EXPECT_EQ(t.terrain_class, TerrainClass::Floor);
  EXPECT_TRUE(t.passable);
  EXPECT_NEAR(t.incline, 0.0, 1e-9);
  EXPECT_EQ(t.nodes, 41u * 13u);  // x 1.0 .. 3.0 and y -0.3 .. 0.3 at 0.05 m
}

TEST(DemTruth, RampOfKnownAngle) {
  const DemTruth t20 = truthAt(*makeDem(rampFrom(0.9, 20.0)));
  ASSERT_TRUE(t20.valid) << t20.reason;
  EXPECT_EQ(t20.kind, DemKind::Ramp);
  EXPECT_TRUE(t20.passable);
  EXPECT_NEAR(t20.incline, 20.0 * kDeg, 0.1 * kDeg);
  const DemTruth t40 = truthAt(*makeDem(rampFrom(0.9, 40.0)));
  EXPECT_EQ(t40.kind, DemKind::Ramp);
  EXPECT_EQ(t40.terrain_class, TerrainClass::Ramp);
  EXPECT_FALSE(t40.passable);  // steeper than 35 deg
  EXPECT_NEAR(t40.incline, 40.0 * kDeg, 0.1 * kDeg);
}

TEST(DemTruth, StepsUpAndDown) {
  const DemTruth up = truthAt(*makeDem(stepAt(2.0, 0.3)));
  EXPECT_EQ(up.kind, DemKind::Step);
  EXPECT_EQ(up.terrain_class, TerrainClass::Plateau);
  EXPECT_FALSE(up.passable);
  EXPECT_NEAR(up.max_jump, 0.3, 1e-6);
  EXPECT_NEAR(up.split_at, 1.975, 1e-6);  // between the nodes at 1.95 and 2.0
  const DemTruth down = truthAt(*makeDem(stepAt(2.0, -0.3)));
  EXPECT_EQ(down.kind, DemKind::Step);
  EXPECT_EQ(down.terrain_class, TerrainClass::Canyon);
  EXPECT_FALSE(down.passable);
  // A step the robot can take is no step: a passable slight rise.
  const DemTruth low = truthAt(*makeDem(stepAt(2.0, 0.15)));
  EXPECT_NE(low.kind, DemKind::Step);
  EXPECT_TRUE(low.passable);
  // Exactly the limit passes (1 um slack).
  EXPECT_TRUE(truthAt(*makeDem(stepAt(2.0, 0.2))).passable);
}

TEST(DemTruth, StepAcrossARotatedHeading) {
  // The edge at y = 2 and the robot heading +y: the corridor turns with the robot.
  const auto f = makeDem([](double, double y) { return y < 2.0 ? 0.0 : 0.3; });
  const DemTruth t = truthAt(*f, 0.0, 0.0, M_PI / 2);
  EXPECT_EQ(t.kind, DemKind::Step);
  EXPECT_EQ(t.terrain_class, TerrainClass::Plateau);
  // Heading -y, the same edge is behind the robot: floor.
  EXPECT_EQ(truthAt(*f, 0.0, 0.0, -M_PI / 2).kind, DemKind::Floor);
}

TEST(DemTruth, RockIsObstacleAndLowRockIsNot) {
  const auto rock = [](double top) {
    return [top](double x, double y) {
      return std::abs(x - 2.0) < 0.16 && std::abs(y) < 0.16 ? top : 0.0;
    };
  };
  const DemTruth high = truthAt(*makeDem(rock(0.5)));
  EXPECT_EQ(high.kind, DemKind::Obstacle);
  EXPECT_EQ(high.terrain_class, TerrainClass::Obstacle);
  EXPECT_FALSE(high.passable);
  const DemTruth low = truthAt(*makeDem(rock(0.1)));
  EXPECT_EQ(low.kind, DemKind::Floor);
  EXPECT_TRUE(low.passable);
  // Beside the corridor (0.6 m wide) a rock does not count.
  const DemTruth aside = truthAt(*makeDem([](double x, double y) {
    return std::abs(x - 2.0) < 0.16 && std::abs(y - 0.6) < 0.16 ? 0.5 : 0.0;
  }));
  EXPECT_EQ(aside.kind, DemKind::Floor);
}

TEST(DemTruth, PlacementFollowsTheFootprintPlane) {
  const auto f = makeDem(rampFrom(-10.0, 20.0));
  const DemRobot robot;
  const DemPlacement ahead = placeRobot(*f, 0.5, 0.0, 0.0, robot);
  ASSERT_TRUE(ahead.valid) << ahead.reason;
  EXPECT_NEAR(ahead.pose.z, f->heightAt(0.5, 0.0), 1e-4);
  EXPECT_NEAR(ahead.pitch, -20.0 * kDeg, 1e-4);  // ground rising ahead: nose up
  EXPECT_NEAR(ahead.roll, 0.0, 1e-6);
  const DemPlacement across = placeRobot(*f, 0.5, 0.0, M_PI / 2, robot);
  ASSERT_TRUE(across.valid);
  EXPECT_NEAR(across.pitch, 0.0, 1e-4);
  EXPECT_NEAR(std::abs(across.roll), 20.0 * kDeg, 1e-4);
  // On a ramp, the truth is the ramp relative to the level robot frame.
  const DemTruth t = demTruth(*f, ahead.pose, robot);
  EXPECT_EQ(t.kind, DemKind::Ramp);
  EXPECT_NEAR(t.incline, 20.0 * kDeg, 0.1 * kDeg);
}

TEST(DemTruth, PosesOnNodataSteepOrCoarseGroundAreRefused) {
  auto f = makeDem([](double, double) { return 0.0; });
  const DemRobot robot;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const auto blank = [&](double x, double y) {
    for (int j = 0; j < f->ny; ++j)
      for (int i = 0; i < f->nx; ++i)
        if ((f->node(i, j) - Eigen::Vector2d(x, y)).norm() < 0.1)
          f->heights[static_cast<std::size_t>(j) * f->nx + i] = nan;
  };
  blank(0.0, 0.0);  // under the robot
  blank(2.0, 0.0);  // in the corridor
  DemPlacement p = placeRobot(*f, 0.0, 0.0, 0.0, robot);
  EXPECT_FALSE(p.valid);
  EXPECT_EQ(p.reason, "footprint on nodata");
  p = placeRobot(*f, 0.0, 1.0, 0.0, robot);  // beside both holes: fine
  ASSERT_TRUE(p.valid) << p.reason;
  p = placeRobot(*f, 0.0, 0.0, M_PI / 2, robot);
  EXPECT_FALSE(p.valid);
  // From x = -1 the corridor covers world x 0 .. 2: over both holes.
  DemTruth t = demTruth(*f, {-1.0f, 0.f, 0.f, 0.f}, robot);
  EXPECT_FALSE(t.valid);
  EXPECT_EQ(t.reason, "corridor on nodata");
  t = demTruth(*f, {4.0f, 0.f, 0.f, 0.f}, robot);
  EXPECT_FALSE(t.valid);
  EXPECT_EQ(t.reason, "corridor off the grid");
  EXPECT_FALSE(placeRobot(*makeDem(rampFrom(-10.0, 40.0)), 0.0, 0.0, 0.0, robot).valid);
  t = demTruth(*makeDem([](double, double) { return 0.0; }, 0.4), {0.f, 0.f, 0.f, 0.f}, robot);
  EXPECT_FALSE(t.valid);
  EXPECT_EQ(t.reason, "DEM too coarse for the corridor width");
}

TEST(DemTruth, RobotValidationNamesTheValue) {
  DemRobot r;
  r.ahead_far = 0.5;
  EXPECT_THROW(r.validate(), std::invalid_argument);
  r = DemRobot();
  r.limits.max_step = 0.0;
  EXPECT_THROW(r.validate(), std::invalid_argument);
  EXPECT_NO_THROW(DemRobot().validate());
}

}  // namespace
