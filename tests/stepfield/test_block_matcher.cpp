// BlockMatcher and BlockTerrainMap on synthetic block sets: a random stepfield in a world frame,
// seen by a robot at known poses through exact grids, so every expected motion is the known one.
#include <pcl_terrain/stepfield/block_matcher.h>
#include <pcl_terrain/stepfield/block_terrain_map.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

using namespace pcl_terrain;

namespace block_match_test {

constexpr double kDegToRad = M_PI / 180.0;

/// A stepfield in the world: cell (i, j) of `grid` (world frame) has height heights[j * n + i].
struct World {
  GridPose grid{12 * kDegToRad, 0.02, 0.05, 0.09};
  int n = 30;
  std::vector<double> heights;
  double height(int i, int j) const { return heights[static_cast<std::size_t>(j) * n + i]; }
};

World randomWorld(std::uint32_t seed) {
  World w;
  std::mt19937 rng(seed);
  const double levels[] = {0.05, 0.1, 0.2, 0.3, 0.4};
  std::uniform_int_distribution<int> pick(0, 4);
  for (int k = 0; k < w.n * w.n; ++k) w.heights.push_back(levels[pick(rng)]);
  return w;
}

/// The world grid as seen from a robot at `pose` (world frame), theta in [0, 90 deg).
GridPose gridInRobotFrame(const GridPose& world_grid, const PlanarPose& pose) {
  const Eigen::Vector2d t = world_grid.toGrid({pose.x, pose.y});
  GridPose g = world_grid;
  g.theta = world_grid.theta - pose.yaw;
  g.offset_x = world_grid.offset_x - t.x();
  g.offset_y = world_grid.offset_y - t.y();
  return g.normalised();
}

/// Blocks a robot at `pose` sees: world cells whose centre lies in x in [0.2, 0.2 + depth], |y| <=
/// half_width of the robot frame, indexed on the robot-frame grid, heights + Gaussian noise [m] +
/// lift [m].
std::vector<Block> view(const World& w, const PlanarPose& pose, GridPose& grid, double noise = 0.0,
                        std::uint32_t seed = 1, double lift = 0.0, double depth = 1.5,
                        double half_width = 0.8) {
  grid = gridInRobotFrame(w.grid, pose);
  std::mt19937 rng(seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  const PlanarPose to_robot = pose.inverse();
  std::vector<Block> out;
  for (int j = 0; j < w.n; ++j)
    for (int i = 0; i < w.n; ++i) {
      const Eigen::Vector2d c = to_robot.apply(w.grid.cellCentre(i, j));
      if (c.x() < 0.2 || c.x() > 0.2 + depth || std::abs(c.y()) > half_width) continue;
      Block b;
      const Eigen::Vector2i ab = grid.cellOf(c);
      b.a = ab.x();
      b.b = ab.y();
      b.centre = grid.cellCentre(b.a, b.b);
      b.height = w.height(i, j) + lift + noise * gauss(rng);
      b.theta = grid.theta;
      b.cell = grid.cell;
      b.support = 200;
      out.push_back(b);
    }
  return out;
}

/// Blocks of the world cells a in [a0, a1), b in [b0, b1), indexed after turning the old cell
/// back: new index n with rotateCell(n, q) + shift = old cell (a, b) - origin; heights + lift [m].
std::vector<Block> cellWindow(const World& w, int a0, int a1, int b0, int b1, int q = 0,
                              const Eigen::Vector2i& shift = Eigen::Vector2i::Zero(),
                              double lift = 0.0) {
  std::vector<Block> out;
  for (int b = b0; b < b1; ++b)
    for (int a = a0; a < a1; ++a) {
      Block blk;
      const Eigen::Vector2i n = rotateCell(a - shift.x(), b - shift.y(), 4 - q);
      blk.a = n.x();
      blk.b = n.y();
      blk.height = w.height(a, b) + lift;
      blk.support = 200;
      out.push_back(blk);
    }
  return out;
}

/// Distance between two poses' translations [m] and the wrapped yaw difference [rad].
void expectPoseNear(const PlanarPose& got, const PlanarPose& want, double tol_m, double tol_rad,
                    const std::string& what) {
  EXPECT_NEAR(got.x, want.x, tol_m) << what;
  EXPECT_NEAR(got.y, want.y, tol_m) << what;
  EXPECT_NEAR(wrapAngle(got.yaw - want.yaw), 0.0, tol_rad) << what;
}

}  // namespace block_match_test

using namespace block_match_test;

TEST(PlanarPose, ComposeInverseAndWrap) {
  const PlanarPose a{1.0, 2.0, 30 * kDegToRad}, b{0.5, -0.2, -100 * kDegToRad};
  const PlanarPose id = a.compose(a.inverse());
  EXPECT_NEAR(id.x, 0.0, 1e-12);
  EXPECT_NEAR(id.y, 0.0, 1e-12);
  EXPECT_NEAR(id.yaw, 0.0, 1e-12);
  const Eigen::Vector2d p(0.3, 0.7);
  const Eigen::Vector2d ab = a.compose(b).apply(p), step = a.apply(b.apply(p));
  EXPECT_NEAR((ab - step).norm(), 0.0, 1e-12);
  EXPECT_NEAR(wrapAngle(3 * M_PI), M_PI, 1e-12);
  EXPECT_NEAR(wrapAngle(-M_PI), M_PI, 1e-12);
}

TEST(BlockMatcher, RotateCellTurnsCellCentresAboutTheGridOrigin) {
  EXPECT_EQ(rotateCell(2, 5, 1), Eigen::Vector2i(-6, 2));
  EXPECT_EQ(rotateCell(2, 5, 2), Eigen::Vector2i(-3, -6));
  EXPECT_EQ(rotateCell(2, 5, 4), Eigen::Vector2i(2, 5));
  EXPECT_EQ(rotateCell(2, 5, -1), rotateCell(2, 5, 3));
}

// Index level: the new model is a window of the old cells, its indices turned by q and moved by
// -shift; the match must give back exactly (q, shift), the lift and the overlap count.
TEST(BlockMatcher, RecoversExactCellShiftRotationAndHeightOffset) {
  const World w = randomWorld(21);
  const std::vector<Block> old_blocks = cellWindow(w, 0, 12, 0, 10);
  const GridPose grid{0.0, 0.0, 0.0, 0.09};
  // With one grid pose for both, a quarter turn of the indices means the robot turned 90 deg:
  // the search itself is tested here, without the prior (tested below).
  BlockMatcher unweighted;
  unweighted.setPrior([](const PlanarPose&) { return 0.0; });
  for (int q = 0; q < 4; ++q)
    for (const Eigen::Vector2i& shift :
         {Eigen::Vector2i(0, 0), Eigen::Vector2i(3, -2), Eigen::Vector2i(-5, 4)}) {
      // New window: old cells a in [4, 16), b in [2, 12): 8 x 8 = 64 of them inside the old model.
      const std::vector<Block> new_blocks = cellWindow(w, 4, 16, 2, 12, q, shift, 0.123);
      const BlockMatch r = unweighted.match(old_blocks, grid, new_blocks, grid);
      const std::string what = "q " + std::to_string(q) + " shift " + std::to_string(shift.x()) +
                               "," + std::to_string(shift.y());
      ASSERT_TRUE(r.valid) << what;
      EXPECT_EQ(r.rotation, q) << what;
      EXPECT_EQ(r.shift, shift) << what;
      EXPECT_EQ(r.overlap, 64u) << what;
      EXPECT_NEAR(r.score, 0.0, 1e-12) << what;
      EXPECT_NEAR(r.height_offset, -0.123, 1e-12) << what;
      // A wrong placement on a 5-level random field differs by ~0.1 m on average.
      EXPECT_GT(r.margin, 0.05) << what;
    }
}

// need = max(min overlap, ceil(fraction * smaller model)); a frame smaller than that never matches.
TEST(BlockMatcher, TooLittleOverlapIsInvalid) {
  const World w = randomWorld(22);
  const GridPose grid{0.0, 0.0, 0.0, 0.09};
  const std::vector<Block> old_blocks = cellWindow(w, 0, 10, 0, 10);
  const std::vector<Block> patch = cellWindow(w, 4, 7, 5, 8, 2, {1, 1});  // 3 x 3 = 9 blocks
  BlockMatcher m;  // min overlap 6, fraction 0.3: need = max(6, ceil(2.7)) = 6
  m.setPrior([](const PlanarPose&) { return 0.0; });  // index-level test, as above
  const BlockMatch ok = m.match(old_blocks, grid, patch, grid);
  ASSERT_TRUE(ok.valid);
  EXPECT_EQ(ok.rotation, 2);
  EXPECT_EQ(ok.shift, Eigen::Vector2i(1, 1));
  EXPECT_EQ(ok.overlap, 9u);
  m.setMinOverlap(10);
  const BlockMatch too_small = m.match(old_blocks, grid, patch, grid);
  EXPECT_FALSE(too_small.valid);
  EXPECT_EQ(too_small.placements, 0u);
  EXPECT_TRUE(std::isinf(too_small.margin));
  // The fraction: all 9 of the smaller model must overlap, so only whole-patch placements count.
  m.setMinOverlap(1);
  m.setMinOverlapFraction(1.0);
  const BlockMatch whole = m.match(old_blocks, grid, patch, grid);
  ASSERT_TRUE(whole.valid);
  EXPECT_EQ(whole.overlap, 9u);
  EXPECT_EQ(whole.shift, Eigen::Vector2i(1, 1));
  // 4 rotations x (10 - 3 + 1)^2 positions of a 3 x 3 patch wholly inside a 10 x 10 model.
  EXPECT_EQ(whole.placements, 4u * 8u * 8u);
}

// Each yaw turns the robot-frame grid into a different one of the 4 index rotations.
TEST(BlockMatcher, RecoversKnownMotionUnderAllFourGridRotations) {
  const World w = randomWorld(11);
  const PlanarPose p1{0.4, 1.3, 5 * kDegToRad};
  GridPose g1;
  const std::vector<Block> b1 = view(w, p1, g1);
  std::vector<int> rotations;
  for (double yaw_deg : {3.0, 93.0, -177.0, -88.0}) {
    const PlanarPose step{0.12, -0.05, yaw_deg * kDegToRad};
    // Turning on the spot by ~90 deg would leave no overlap: keep the robot looking at the same
    // patch.
    PlanarPose p2 = p1.compose(step);
    const Eigen::Vector2d look = p1.apply({1.0, 0.0});
    const Eigen::Vector2d back = PlanarPose{0, 0, p2.yaw}.apply({0.95, 0.05});
    p2.x = look.x() - back.x();
    p2.y = look.y() - back.y();
    GridPose g2;
    const std::vector<Block> b2 = view(w, p2, g2, 0.004, 7);
    // Turns of up to 177 deg and 2 m between two frames are far beyond one frame's motion, so the
    // default prior (0.05 m/m) would rightly distrust them: the grid algebra is tested without it.
    BlockMatcher m;
    m.setPrior([](const PlanarPose&) { return 0.0; });
    const BlockMatch r = m.match(b1, g1, b2, g2);
    ASSERT_TRUE(r.valid) << yaw_deg;
    const PlanarPose want = p1.inverse().compose(p2);
    expectPoseNear(r.pose, want, 1e-9, 1e-9, "yaw " + std::to_string(yaw_deg));
    expectPoseNear(r.motion, want, 1e-9, 1e-9, "motion, yaw " + std::to_string(yaw_deg));
    EXPECT_LT(r.score, 0.01)
        << yaw_deg;  // noise 4 mm: mean |d - mean d| about 0.8 * 4 * sqrt(2) mm
    EXPECT_GT(r.margin, 0.03) << yaw_deg;
    EXPECT_GE(r.overlap, 30u) << yaw_deg;
    rotations.push_back(r.rotation);
  }
  std::sort(rotations.begin(), rotations.end());
  EXPECT_EQ(rotations, (std::vector<int>{0, 1, 2, 3}));
}

TEST(BlockMatcher, PartialOverlapAndAHeightChangeAreMatched) {
  const World w = randomWorld(12);
  const PlanarPose p1{0.3, 1.2, -8 * kDegToRad};
  const PlanarPose p2 =
      p1.compose({0.75, 0.1, 4 * kDegToRad});  // about half the 1.5 m deep view left in common
  GridPose g1, g2;
  const std::vector<Block> b1 = view(w, p1, g1),
                           b2 = view(w, p2, g2, 0.003, 3, 0.07);  // robot 7 cm lower
  const BlockMatch r = BlockMatcher().match(b1, g1, b2, g2);
  ASSERT_TRUE(r.valid);
  expectPoseNear(r.pose, p1.inverse().compose(p2), 1e-9, 1e-9, "partial");
  EXPECT_NEAR(r.height_offset, -0.07, 0.003);  // mean of the noise over > 50 blocks
  EXPECT_LT(r.overlap, b1.size() * 7 / 10);
  EXPECT_GT(r.overlap, b1.size() * 3 / 10);
}

TEST(BlockMatcher, FlatFieldIsAmbiguousAndDisjointModelsDoNotMatch) {
  World flat = randomWorld(13);
  for (double& h : flat.heights) h = 0.1;
  GridPose g1, g2;
  const std::vector<Block> b1 = view(flat, {0.3, 1.0, 0.0}, g1),
                           b2 = view(flat, {0.5, 1.0, 0.0}, g2);
  const BlockMatch r = BlockMatcher().match(b1, g1, b2, g2);
  ASSERT_TRUE(r.valid);
  EXPECT_NEAR(r.score, 0.0, 1e-12);
  // Only the prior separates placements: one cell less motion is worth 0.05 * 0.09 m.
  EXPECT_LT(r.margin, 0.0046);

  BlockMatcher strict;
  strict.setMinOverlap(static_cast<std::size_t>(b1.size() + 1));
  EXPECT_FALSE(strict.match(b1, g1, b2, g2).valid);
  EXPECT_FALSE(BlockMatcher().match({}, g1, b2, g2).valid);
}

// A field that repeats every 3 cells along its u axis: the shifts 3 cells apart score alike, the
// prior decides. The default prefers the least motion, a motion model's prior the predicted one.
TEST(BlockMatcher, PriorIsPluggableAndDecidesBetweenRepeats) {
  World w = randomWorld(14);
  w.grid.theta = 0.0;
  for (int j = 0; j < w.n; ++j)
    for (int i = 0; i < w.n; ++i) w.heights[j * w.n + i] = w.height(i % 3, j);
  const PlanarPose p1{0.2, 1.35, 0.0}, p2{0.2 + 3 * 0.09 + 0.01, 1.35, 0.0};
  GridPose g1, g2;
  const std::vector<Block> b1 = view(w, p1, g1), b2 = view(w, p2, g2);
  const PlanarPose truth = p1.inverse().compose(p2);

  BlockMatcher m;
  const BlockMatch least = m.match(b1, g1, b2, g2);
  ASSERT_TRUE(least.valid);
  EXPECT_NEAR(least.score, 0.0, 1e-12);
  EXPECT_NEAR(least.pose.x, truth.x - 3 * 0.09, 1e-9);  // the repeat needing the least motion

  m.setPrior(predictedMotionPrior(PlanarPose{0.3, 0.0, 0.0}));
  const BlockMatch predicted = m.match(b1, g1, b2, g2);
  expectPoseNear(predicted.pose, truth, 1e-9, 1e-9, "predicted prior");
  EXPECT_GT(predicted.margin, 0.0);

  int calls = 0;
  m.setPrior([&calls](const PlanarPose&) {
    ++calls;
    return 0.0;
  });
  const std::size_t placements = m.match(b1, g1, b2, g2).placements;
  // Called only where a placement could still beat the two best costs (penalties are >= 0).
  EXPECT_LE(static_cast<std::size_t>(calls), placements);
  EXPECT_GT(calls, 0);

  m.setPrior([](const PlanarPose&) { return -1.0; });
  try {
    m.match(b1, g1, b2, g2);
    ADD_FAILURE() << "a negative penalty must throw";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("motion prior returned"), std::string::npos) << e.what();
  }
  EXPECT_THROW(m.setPrior(MotionPrior{}), std::invalid_argument);
  EXPECT_THROW(m.setMinOverlap(0), std::invalid_argument);
  EXPECT_THROW(m.setMinOverlapFraction(1.5), std::invalid_argument);
}

TEST(BlockTerrainMap, FirstFrameInitialisesEmptyAndTooSmallFramesLeaveTheMapAlone) {
  const World w = randomWorld(15);
  const PlanarPose p1{0.3, 1.3, 0.0};
  GridPose g1;
  const std::vector<Block> b1 = view(w, p1, g1);
  BlockTerrainMap map;
  const MapUpdate none = map.update({}, g1);
  EXPECT_EQ(none.status, MapUpdateStatus::NoBlocks);
  EXPECT_FALSE(none.motion_known);
  EXPECT_TRUE(map.empty());
  const MapUpdate first = map.update(b1, g1);
  EXPECT_EQ(first.status, MapUpdateStatus::Initialised);
  EXPECT_EQ(first.added, b1.size());
  EXPECT_EQ(first.frame, 1);
  EXPECT_EQ(map.size(), b1.size());
  const MapUpdate empty = map.update({}, g1);
  EXPECT_EQ(empty.status, MapUpdateStatus::NoBlocks);
  EXPECT_STREQ(toString(empty.status), "no_blocks");
  EXPECT_EQ(map.size(), b1.size());
  // Blocks of another grid index are not this grid's.
  std::vector<Block> other = b1;
  for (Block& b : other) b.grid = 1;
  EXPECT_EQ(map.update(other, g1).status, MapUpdateStatus::NoBlocks);
  // A frame smaller than the minimum overlap (default 6) cannot be placed at all.
  const std::vector<Block> few(b1.begin(), b1.begin() + 5);
  const MapUpdate small = map.update(few, g1);
  EXPECT_EQ(small.status, MapUpdateStatus::NoOverlap);
  EXPECT_FALSE(small.motion_known);
  EXPECT_FALSE(small.match.valid);
  EXPECT_EQ(small.merged + small.added, 0u);
  EXPECT_EQ(map.size(), b1.size());
  EXPECT_EQ(map.frames(), 5);
  EXPECT_STREQ(toString(MapUpdateStatus::Initialised), "initialised");
  EXPECT_STREQ(toString(MapUpdateStatus::Merged), "merged");
  EXPECT_STREQ(toString(MapUpdateStatus::NoOverlap), "no_overlap");
  EXPECT_STREQ(toString(MapUpdateStatus::Poor), "poor");
  EXPECT_STREQ(toString(MapUpdateStatus::Ambiguous), "ambiguous");
  EXPECT_THROW(BlockTerrainMap(BlockTerrainMapSettings{-1.0, 0.03, 0.005}), std::invalid_argument);
  EXPECT_THROW(BlockTerrainMap(BlockTerrainMapSettings{0.025, 0.03, 0.005, -1.0}),
               std::invalid_argument);
}

TEST(BlockTerrainMap, MergesWithConfidenceAndKeepsBlocksOutOfView) {
  const World w = randomWorld(16);
  const PlanarPose p1{0.3, 1.3, 3 * kDegToRad}, p2 = p1.compose({0.4, 0.05, -6 * kDegToRad});
  GridPose g1, g2;
  const std::vector<Block> b1 = view(w, p1, g1);
  std::vector<Block> b2 = view(w, p2, g2);
  // One block of frame 2 is 0.1 m off: it must lower that block's confidence, not the others'.
  std::size_t odd = 0;  // a block frame 1 saw well inside its view
  for (; odd < b2.size(); ++odd) {
    const Eigen::Vector2d in_p1 = p1.inverse().apply(p2.apply(b2[odd].centre));
    if (in_p1.x() > 0.5 && in_p1.x() < 1.5 && std::abs(in_p1.y()) < 0.6) break;
  }
  ASSERT_LT(odd, b2.size());
  b2[odd].height += 0.1;
  b2[odd].support = 100;
  BlockTerrainMap map;
  map.update(b1, g1);
  const MapUpdate u = map.update(b2, g2);
  ASSERT_EQ(u.status, MapUpdateStatus::Merged) << toString(u.status) << " score " << u.match.score;
  EXPECT_TRUE(u.motion_known);
  expectPoseNear(u.pose, p1.inverse().compose(p2), 1e-9, 1e-9, "map pose");
  expectPoseNear(u.motion, p1.inverse().compose(p2), 1e-9, 1e-9, "map motion");
  EXPECT_EQ(u.merged + u.added, b2.size());
  EXPECT_EQ(map.size(), b1.size() + u.added);  // frame 1's blocks behind the robot stay
  // The centroid shift (seed) takes the odd block's 0.1 m into the mean over the overlap.
  const double offset = -0.1 / u.match.overlap;
  EXPECT_NEAR(u.match.height_offset, offset, 1e-12);

  // In the current robot frame the map's blocks sit at the world cells' centres seen from p2.
  const PlanarPose to_robot = p2.inverse();
  std::size_t checked = 0;
  const Eigen::Vector2d odd_centre = g2.cellCentre(b2[odd].a, b2[odd].b);
  for (const MapBlock& mb : map.blocksInRobotFrame()) {
    const Eigen::Vector2d world = p2.apply(mb.block.centre);
    const Eigen::Vector2i ij = w.grid.cellOf(world);
    ASSERT_GE(ij.x(), 0);
    ASSERT_LT(ij.x(), w.n);
    EXPECT_NEAR((to_robot.apply(w.grid.cellCentre(ij.x(), ij.y())) - mb.block.centre).norm(), 0.0,
                1e-9);
    EXPECT_NEAR(mb.block.theta, g2.theta, 1e-9);
    const bool is_odd = (mb.block.centre - odd_centre).norm() < 1e-6;
    if (is_odd) {
      EXPECT_EQ(mb.observations, 2);
      EXPECT_EQ(mb.agreeing, 1);
      EXPECT_NEAR(mb.confidence, 0.5 * 2.0 / 3.0, 1e-12);
      // Outweighed (support 100 against 200): frame 1's height stays, not a mean between levels.
      EXPECT_NEAR(mb.block.height, w.height(ij.x(), ij.y()), 1e-12);
      ++checked;
    } else {
      if (mb.observations == 2) {
        EXPECT_NEAR(mb.block.height, w.height(ij.x(), ij.y()) + 0.5 * offset, 1e-9);
        EXPECT_EQ(mb.agreeing, 2);
        EXPECT_NEAR(mb.confidence, 2.0 / 3.0, 1e-12);
        EXPECT_EQ(mb.last_seen, 1);
      } else {
        // Frame 1's blocks as they were, frame 2's new ones with the offset.
        EXPECT_NEAR(mb.block.height, w.height(ij.x(), ij.y()) + (mb.last_seen == 1 ? offset : 0.0),
                    1e-9);
        EXPECT_NEAR(mb.confidence, 1.0 / 3.0, 1e-12);
      }
    }
  }
  EXPECT_EQ(checked, 1u);
  // The robot drove 0.4 m: ground it now stands on (|x| < 0.2 m) was seen only by frame 1
  // (views start 0.2 m ahead) and is still mapped.
  std::size_t under_robot = 0;
  for (const MapBlock& mb : map.blocksInRobotFrame())
    if (std::abs(mb.block.centre.x()) < 0.2 && std::abs(mb.block.centre.y()) < 0.2) {
      EXPECT_EQ(mb.last_seen, 0);
      ++under_robot;
    }
  EXPECT_GE(under_robot, 12u);  // about (0.4 / 0.09)^2 cells
}

// Same pose four times; one block's observations disagree with frame 1 by 0.1 m: outweighed it
// lowers confidence, outweighing it replaces the height, agreeing with the new height raises it.
TEST(BlockTerrainMap, ConfidenceRisesWithAgreementAndDisagreementReplacesWhenOutweighed) {
  const World w = randomWorld(19);
  const PlanarPose p{0.3, 1.3, 7 * kDegToRad};
  GridPose g;
  const std::vector<Block> clean = view(w, p, g);
  ASSERT_GT(clean.size(), 40u);
  const std::size_t odd = clean.size() / 2, normal = odd + 1;
  const auto frame = [&](double odd_lift, std::size_t odd_support) {
    std::vector<Block> b = clean;
    b[odd].height += odd_lift;
    b[odd].support = odd_support;
    return b;
  };
  const auto find = [&](const BlockTerrainMap& map, std::size_t k) {
    for (const MapBlock& mb : map.blocksInMapFrame())
      if (mb.block.a == clean[k].a && mb.block.b == clean[k].b) return mb;
    ADD_FAILURE() << "block " << k << " not in the map";
    return MapBlock{};
  };
  const double truth = clean[odd].height, truth_normal = clean[normal].height;
  BlockTerrainMap map;
  ASSERT_EQ(map.update(clean, g).status, MapUpdateStatus::Initialised);
  EXPECT_NEAR(find(map, normal).confidence, 1.0 / 3.0, 1e-12);

  // Frame 2: the odd block +0.1 m with support 100 against the estimate's 200: kept, evidence 100.
  const MapUpdate u2 = map.update(frame(0.1, 100), g);
  ASSERT_EQ(u2.status, MapUpdateStatus::Merged) << toString(u2.status);
  EXPECT_EQ(u2.merged, clean.size());
  EXPECT_EQ(u2.added, 0u);
  MapBlock m = find(map, odd);
  EXPECT_NEAR(m.block.height, truth, 1e-12);
  EXPECT_EQ(m.observations, 2);
  EXPECT_EQ(m.agreeing, 1);
  EXPECT_NEAR(m.confidence, 1.0 / 3.0, 1e-12);
  MapBlock n = find(map, normal);
  EXPECT_NEAR(n.block.height, truth_normal + 0.5 * u2.match.height_offset, 1e-12);
  EXPECT_EQ(n.agreeing, 2);
  EXPECT_NEAR(n.confidence, 2.0 / 3.0, 1e-12);

  // Frame 3: +0.1 m again with support 200 > 100 left: the estimate is replaced, agreeing = 1.
  const MapUpdate u3 = map.update(frame(0.1, 200), g);
  ASSERT_EQ(u3.status, MapUpdateStatus::Merged) << toString(u3.status);
  m = find(map, odd);
  const double replaced = truth + 0.1 + u3.match.height_offset;
  EXPECT_NEAR(m.block.height, replaced, 1e-12);
  EXPECT_EQ(m.observations, 3);
  EXPECT_EQ(m.agreeing, 1);
  EXPECT_NEAR(m.confidence, 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(find(map, normal).confidence, 1.0, 1e-12);

  // Frame 4 agrees with the replacement: confidence 2 / 4, weighted mean with evidence 100 + 200.
  const MapUpdate u4 = map.update(frame(0.1, 200), g);
  ASSERT_EQ(u4.status, MapUpdateStatus::Merged) << toString(u4.status);
  m = find(map, odd);
  EXPECT_NEAR(m.block.height,
              (100.0 * replaced + 200.0 * (truth + 0.1 + u4.match.height_offset)) / 300.0, 1e-12);
  EXPECT_EQ(m.observations, 4);
  EXPECT_EQ(m.agreeing, 2);
  EXPECT_NEAR(m.confidence, 0.5, 1e-12);
  EXPECT_EQ(m.last_seen, 3);
  EXPECT_EQ(map.size(), clean.size());
}

// Only map blocks within match_radius of the last known pose take part in the matching.
TEST(BlockTerrainMap, MatchRadiusLimitsTheMapBlocksMatched) {
  const World w = randomWorld(23);
  const PlanarPose p1{0.3, 1.3, 4 * kDegToRad}, p2 = p1.compose({0.3, 0.02, 2 * kDegToRad});
  GridPose g1, g2;
  const std::vector<Block> b1 = view(w, p1, g1), b2 = view(w, p2, g2);
  std::size_t near = 0;  // frame-1 blocks within 0.3 m of the robot (views start 0.2 m ahead)
  for (const Block& b : b1) near += b.centre.norm() <= 0.3;
  ASSERT_LT(near, 6u);  // fewer than the minimum overlap
  BlockTerrainMapSettings s;
  s.match_radius = 0.3;
  BlockTerrainMap narrow(s), wide;
  narrow.update(b1, g1);
  wide.update(b1, g1);
  EXPECT_EQ(narrow.update(b2, g2).status, MapUpdateStatus::NoOverlap);
  const MapUpdate u = wide.update(b2, g2);
  ASSERT_EQ(u.status, MapUpdateStatus::Merged) << toString(u.status);
  expectPoseNear(u.pose, p1.inverse().compose(p2), 1e-9, 1e-9, "wide");
  EXPECT_EQ(narrow.size(), b1.size());  // blocks outside the radius are kept, only not matched
}

TEST(BlockTerrainMap, PoorAndAmbiguousFramesAreFlaggedAndNotMerged) {
  const World w = randomWorld(17), other = randomWorld(18);
  const PlanarPose p1{0.3, 1.3, 0.0};
  GridPose g1, g2;
  const std::vector<Block> b1 = view(w, p1, g1);
  BlockTerrainMap map;
  map.update(b1, g1);
  const std::vector<MapBlock> before = map.blocksInMapFrame();

  const MapUpdate poor = map.update(view(other, p1.compose({0.2, 0, 0}), g2), g2);
  EXPECT_EQ(poor.status, MapUpdateStatus::Poor);
  EXPECT_GT(poor.match.score, map.settings().max_score);
  EXPECT_FALSE(poor.motion_known);

  World flat = w;
  for (double& h : flat.heights) h = 0.2;
  const MapUpdate amb = map.update(view(flat, p1, g2), g2);
  // Against a random map a flat frame scores badly too; either way it must not be merged.
  EXPECT_TRUE(amb.status == MapUpdateStatus::Poor || amb.status == MapUpdateStatus::Ambiguous)
      << toString(amb.status);

  BlockTerrainMap flat_map;
  flat_map.update(view(flat, p1, g1), g1);
  const MapUpdate amb2 = flat_map.update(view(flat, p1.compose({0.1, 0, 0}), g2), g2);
  EXPECT_EQ(amb2.status, MapUpdateStatus::Ambiguous);
  EXPECT_LT(amb2.match.margin, flat_map.settings().min_margin);
  EXPECT_EQ(flat_map.blocksInMapFrame().size(), view(flat, p1, g1).size());

  const std::vector<MapBlock> after = map.blocksInMapFrame();
  ASSERT_EQ(after.size(), before.size());
  for (std::size_t k = 0; k < after.size(); ++k) {
    EXPECT_EQ(after[k].observations, 1);
    EXPECT_EQ(after[k].block.height, before[k].block.height);
  }
  EXPECT_EQ(map.pose().x, 0.0);
}
