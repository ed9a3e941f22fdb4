// The scene label rules on hand-made visible faces: every branch and threshold.
#include <pcl_terrain/sim/scene_label.h>

#include <gtest/gtest.h>

#include <cmath>

namespace pcl_terrain::sim {
namespace {

constexpr double kH = 0.45;  // sensor height

VisibleFace horizontal(double height_above_ground, std::size_t n) {
  VisibleFace f;
  f.d = -kH + height_above_ground;  // n = (0, 0, 1): n . p = z
  f.count = n;
  return f;
}

VisibleFace inclined(double deg, std::size_t n) {
  VisibleFace f;
  const double a = deg * M_PI / 180;
  f.nx = -std::sin(a);
  f.nz = std::cos(a);
  f.d = -kH * std::cos(a);
  f.count = n;
  return f;
}

VisibleFace obstacle(std::size_t n) {
  VisibleFace f;
  f.nx = -1;
  f.nz = 0;
  f.d = -2;
  f.count = n;
  f.obstacle = true;
  return f;
}

SceneLabel label(std::vector<VisibleFace> faces) {
  return computeSceneLabel(std::move(faces), kH, {}, {});
}

TEST(SceneLabel, FloorPlateauCanyonByHeight) {
  auto l = label({horizontal(0.0, 1000)});
  EXPECT_TRUE(l.valid);
  EXPECT_EQ(l.terrain_class, TerrainClass::Floor);
  EXPECT_TRUE(l.passable);
  l = label({horizontal(0.1, 700), horizontal(0.0, 300)});
  EXPECT_EQ(l.terrain_class, TerrainClass::Plateau);
  EXPECT_NEAR(l.step, 0.1, 1e-9);
  EXPECT_TRUE(l.passable);
  l = label({horizontal(0.3, 700), horizontal(0.0, 300)});
  EXPECT_EQ(l.terrain_class, TerrainClass::Plateau);
  EXPECT_FALSE(l.passable);  // > 0.2 m step
  l = label({horizontal(-0.15, 600), horizontal(0.0, 400)});
  EXPECT_EQ(l.terrain_class, TerrainClass::Canyon);
  EXPECT_TRUE(l.passable);
  l = label({horizontal(0.04, 1000)});
  EXPECT_EQ(l.terrain_class, TerrainClass::Floor);  // within the 5 cm floor tolerance
}

TEST(SceneLabel, RampPassableUpTo35Degrees) {
  auto l = label({inclined(20, 800), horizontal(0, 200)});
  EXPECT_EQ(l.terrain_class, TerrainClass::Ramp);
  EXPECT_NEAR(l.incline * 180 / M_PI, 20, 1e-6);
  EXPECT_TRUE(l.passable);
  l = label({inclined(40, 800), horizontal(0, 200)});
  EXPECT_EQ(l.terrain_class, TerrainClass::Ramp);
  EXPECT_FALSE(l.passable);
  l = label({inclined(3, 1000)});  // below the 5 deg ramp threshold
  EXPECT_EQ(l.terrain_class, TerrainClass::Floor);
  l = label({inclined(60, 1000)});  // steeper than any terrain: an obstacle surface
  EXPECT_EQ(l.terrain_class, TerrainClass::Obstacle);
}

TEST(SceneLabel, ObstacleShareAndDominance) {
  auto l = label({horizontal(0, 760), obstacle(240)});  // 24 % obstacle: still floor
  EXPECT_EQ(l.terrain_class, TerrainClass::Floor);
  l = label({horizontal(0, 740), obstacle(260)});  // 26 %: obstacle
  EXPECT_EQ(l.terrain_class, TerrainClass::Obstacle);
  EXPECT_FALSE(l.passable);
  EXPECT_NEAR(l.obstacle_share, 0.26, 1e-9);
  // Many small planes (a stepfield): none dominates
  std::vector<VisibleFace> posts;
  for (int i = 0; i < 5; ++i) posts.push_back(horizontal(0.1 * (i + 1), 200));
  l = label(posts);
  EXPECT_EQ(l.terrain_class, TerrainClass::Obstacle);
  EXPECT_NEAR(l.dominant_share, 0.2, 1e-9);
}

TEST(SceneLabel, CoplanarFacesMerge) {
  // Two faces of one plane (a platform continuing into the ground) count together: 2 x 30 % = 60 %.
  auto l = label({horizontal(0.1, 300), horizontal(0.1, 300), horizontal(0.0, 400)});
  EXPECT_EQ(l.terrain_class, TerrainClass::Plateau);
  EXPECT_NEAR(l.dominant_share, 0.6, 1e-9);
}

TEST(SceneLabel, RisersCountNowhere) {
  VisibleFace riser = obstacle(5000);
  riser.obstacle = false;
  riser.neutral = true;
  auto l = label({horizontal(0.3, 300), horizontal(0, 200), riser});
  EXPECT_EQ(l.terrain_class, TerrainClass::Plateau);
  EXPECT_EQ(l.points, 500u);
  EXPECT_NEAR(l.dominant_share, 0.6, 1e-9);
}

TEST(SceneLabel, TooFewPointsIsNotValid) {
  auto l = label({horizontal(0, 30)});
  EXPECT_FALSE(l.valid);
  EXPECT_FALSE(l.passable);
  EXPECT_FALSE(label({}).valid);
}

}  // namespace
}  // namespace pcl_terrain::sim
