#include "block_test_scenes.h"

#include <gtest/gtest.h>

using namespace pcl_terrain;
using namespace pcl_terrain::block_test;

// Regions in front: x in [2.5, 5.5) cells holds a = 3, 4, 5; y in [-1.5, 1.5) holds b = -1, 0, 1.

TEST(BlockRegion, HalfOpenRangesOfBlockCentresInCells) {
  const BlockRegion r{2.5, 5.5, -1.5, 1.5};
  EXPECT_TRUE(r.contains(2.5 * kCell, 0.0, kCell));
  EXPECT_FALSE(r.contains(5.5 * kCell, 0.0, kCell));
  EXPECT_TRUE(r.contains(3 * kCell, -1.5 * kCell, kCell));
  EXPECT_FALSE(r.contains(3 * kCell, 1.5 * kCell, kCell));
  EXPECT_DOUBLE_EQ(r.area(), 9.0);
  const BlockRegion under = RobotFootprint{5.0, 4.0, 1.0}.region();
  EXPECT_DOUBLE_EQ(under.forward_min, -1.5);
  EXPECT_DOUBLE_EQ(under.forward_max, 3.5);
  EXPECT_DOUBLE_EQ(under.left_min, -2.0);
  EXPECT_DOUBLE_EQ(under.left_max, 2.0);
}

TEST(BlockFeatureDetector, TallBlockSurroundedByLowerBlocks) {
  std::vector<Block> blocks = flatField();
  const BlockFeatureDetector d =
      detectorFor(BlockPattern::TallBlock, 2.5, 5.5, -1.5, 1.5);  // min_rise 0.08
  EXPECT_FALSE(runDetector(d, blocks).present);
  setHeight(blocks, 4, 0, 0.2);
  setHeight(blocks, 7, 0, 0.3);  // tall, but outside the region
  BlockFeature f = runDetector(d, blocks);
  EXPECT_EQ(f.name, "test");
  EXPECT_TRUE(f.present);
  EXPECT_EQ(f.blocks, indicesOf(blocks, {{4, 0}}));
  // A neighbour only 0.05 m lower: not "surrounded by lower blocks" at 0.08 m.
  setHeight(blocks, 5, 1, 0.15);
  f = runDetector(d, blocks);
  EXPECT_FALSE(f.present);
  EXPECT_TRUE(f.blocks.empty());
  setHeight(blocks, 5, 1, 0.11);  // 0.09 m lower: enough
  EXPECT_EQ(runDetector(d, blocks).blocks, indicesOf(blocks, {{4, 0}}));
}

TEST(BlockFeatureDetector, TallBlockNeedsEnoughObservedNeighbours) {
  std::vector<Block> blocks = flatField(3, 5, 0, 0);  // a single row: two neighbours at most
  setHeight(blocks, 4, 0, 0.2);
  BlockFeatureDetector d = detectorFor(BlockPattern::TallBlock, 2.5, 5.5, -1.5, 1.5);
  EXPECT_FALSE(runDetector(d, blocks).present);
  d.min_neighbours = 2;
  EXPECT_EQ(runDetector(d, blocks).blocks, indicesOf(blocks, {{4, 0}}));
}

TEST(BlockFeatureDetector, HoleLowerThanAllNeighbours) {
  std::vector<Block> blocks = flatField();
  const BlockFeatureDetector d = detectorFor(BlockPattern::Hole, 2.5, 5.5, -1.5, 1.5);
  setHeight(blocks, 3, -1, -0.1);
  setHeight(blocks, 5, 1, -0.05);  // too shallow for 0.08 m
  EXPECT_EQ(runDetector(d, blocks).blocks, indicesOf(blocks, {{3, -1}}));
  setHeight(blocks, 3, -1, -0.07);
  EXPECT_FALSE(runDetector(d, blocks).present);
}

TEST(BlockFeatureDetector, GapShorterThanTheRobotInFront) {
  std::vector<Block> blocks = flatField();
  BlockFeatureDetector d =
      detectorFor(BlockPattern::Gap, 2.5, 8.5, -0.5, 0.5);  // line b = 0, a = 3..8
  d.max_cells = 4;
  EXPECT_FALSE(runDetector(d, blocks).present);
  setHeight(blocks, 4, 0, -0.2);  // low
  removeBlock(blocks, 5, 0);      // unobserved
  EXPECT_EQ(runDetector(d, blocks).blocks, indicesOf(blocks, {{3, 0}, {4, 0}, {6, 0}}));
  // Unobserved cells do not count when told so.
  d.missing_is_low = false;
  EXPECT_FALSE(runDetector(d, blocks).present);
  d.missing_is_low = true;
  // Longer than max_cells: a gap the robot cannot bridge is not this feature.
  setHeight(blocks, 6, 0, -0.2);
  setHeight(blocks, 7, 0, -0.2);
  removeBlock(blocks, 3, 0);
  EXPECT_FALSE(runDetector(d, blocks).present);  // bounded by a = 2 (outside the region) and a = 8
  d.region.forward_min = 1.5;
  EXPECT_FALSE(runDetector(d, blocks).present);  // a run of 5 > 4
  d.max_cells = 5;
  EXPECT_EQ(runDetector(d, blocks).blocks,
            indicesOf(blocks, {{2, 0}, {4, 0}, {6, 0}, {7, 0}, {8, 0}}));
}

TEST(BlockFeatureDetector, GapAcrossTheDirectionOfTravel) {
  std::vector<Block> blocks = flatField();
  BlockFeatureDetector d = detectorFor(BlockPattern::Gap, 3.5, 4.5, -3.5, 3.5);  // line a = 4
  d.axis = BlockAxis::Left;
  d.max_cells = 2;
  removeBlock(blocks, 4, 0);
  setHeight(blocks, 4, 1, -0.3);
  EXPECT_EQ(runDetector(d, blocks).blocks, indicesOf(blocks, {{4, -1}, {4, 1}, {4, 2}}));
  d.axis =
      BlockAxis::Forward;  // along x the bounding blocks (a = 3, 5) lie outside the one-cell region
  EXPECT_FALSE(runDetector(d, blocks).present);
}

TEST(BlockFeatureDetector, RidgeAndRutAlongTheDirectionOfTravel) {
  std::vector<Block> blocks = flatField();
  const BlockFeatureDetector ridge =
      detectorFor(BlockPattern::Ridge, -2.5, 5.5, -1.5, 1.5);  // min_length 3
  for (int a = 0; a <= 3; ++a) setHeight(blocks, a, 0, 0.1);
  setHeight(blocks, 5, 0, 0.1);  // not consecutive with the others
  EXPECT_EQ(runDetector(ridge, blocks).blocks, indicesOf(blocks, {{0, 0}, {1, 0}, {2, 0}, {3, 0}}));
  setHeight(blocks, 2, 1, 0.05);  // a lateral neighbour only 0.05 m lower breaks the run at a = 2
  EXPECT_FALSE(runDetector(ridge, blocks).present);
  setHeight(blocks, 2, 1, 0.0);
  // Rut: the mirror image.
  for (Block& b : blocks) b.height = -b.height;
  const BlockFeatureDetector rut = detectorFor(BlockPattern::Rut, -2.5, 5.5, -1.5, 1.5);
  EXPECT_EQ(runDetector(rut, blocks).blocks, indicesOf(blocks, {{0, 0}, {1, 0}, {2, 0}, {3, 0}}));
  EXPECT_FALSE(runDetector(ridge, blocks).present);
}

TEST(BlockFeatureDetector, RidgeUsesTheGridAxisCloserToTravelWithinTheAngleLimit) {
  // The same index pattern on a grid turned 80 deg: index a now runs across travel, so the
  // blocks (0..3, 0) form a ridge across, not along; (2, -2..2) forms one along.
  std::vector<Block> blocks = flatField(-3, 8, -4, 4, 80.0 * M_PI / 180.0);
  for (int a = 0; a <= 3; ++a) setHeight(blocks, a, 0, 0.1);
  const BlockFeatureDetector ridge = detectorFor(BlockPattern::Ridge, -10, 10, -10, 10);
  EXPECT_FALSE(runDetector(ridge, blocks).present);
  for (Block& b : blocks) b.height = 0.0;
  for (int b = -2; b <= 2; ++b) setHeight(blocks, 2, b, 0.1);
  EXPECT_EQ(runDetector(ridge, blocks).blocks,
            indicesOf(blocks, {{2, -2}, {2, -1}, {2, 0}, {2, 1}, {2, 2}}));
  // 40 deg off the direction of travel is beyond max_angle_deg = 30.
  for (Block& b : blocks) b.theta = 40.0 * M_PI / 180.0;
  for (Block& b : blocks) b.height = 0.0;
  for (int a = 0; a <= 3; ++a) setHeight(blocks, a, 0, 0.1);
  EXPECT_FALSE(runDetector(ridge, blocks).present);
  for (Block& b : blocks) b.theta = 20.0 * M_PI / 180.0;
  EXPECT_EQ(runDetector(ridge, blocks).blocks, indicesOf(blocks, {{0, 0}, {1, 0}, {2, 0}, {3, 0}}));
}

TEST(BlockFeatureDetector, HighBlockAboutToHitTheSide) {
  std::vector<Block> blocks = flatField();
  BlockFeatureDetector d =
      detectorFor(BlockPattern::HighBlock, -2.5, 2.5, 1.5, 2.5);  // b = 2, a = -2..2
  d.min_height = 0.15;
  setHeight(blocks, 0, 2, 0.2);
  setHeight(blocks, 2, 2, 0.15);  // not higher than 0.15
  setHeight(blocks, 4, 2, 0.4);   // ahead of the region
  EXPECT_EQ(runDetector(d, blocks).blocks, indicesOf(blocks, {{0, 2}}));
  setHeight(blocks, 0, 2, 0.1);
  EXPECT_FALSE(runDetector(d, blocks).present);
}

TEST(BlockFeatureDetector, StepUpAndDownAgainstTheBlocksUnderTheRobot) {
  std::vector<Block> blocks = flatField();
  const BlockFeatureDetector up =
      detectorFor(BlockPattern::StepUp, 2.5, 5.5, -1.5, 1.5);  // min_step 0.08
  const BlockFeatureDetector down = detectorFor(BlockPattern::StepDown, 2.5, 5.5, -1.5, 1.5);
  std::vector<std::pair<int, int>> front;
  for (int a = 3; a <= 5; ++a)
    for (int b = -1; b <= 1; ++b) {
      setHeight(blocks, a, b, 0.1);
      front.push_back({a, b});
    }
  // Footprint 5 x 4 cells at the origin: a = -2..2, b = -2..1 (heights 0) -- a = 3.. is in front of
  // it.
  EXPECT_EQ(runDetector(up, blocks).blocks, indicesOf(blocks, front));
  EXPECT_FALSE(runDetector(down, blocks).present);
  for (Block& b : blocks)
    if (b.a <= 2) b.height = 0.05;  // under the robot 0.05: a step of 0.05 only
  EXPECT_FALSE(runDetector(up, blocks).present);
  for (Block& b : blocks)
    if (b.a <= 2) b.height = 0.2;
  EXPECT_EQ(runDetector(down, blocks).blocks, indicesOf(blocks, front));
  // Nothing under the robot: the robot's ground (0) is the reference.
  std::vector<Block> ahead;
  for (const Block& b : blocks)
    if (b.a >= 3) ahead.push_back(b);
  EXPECT_TRUE(runDetector(up, ahead).present);
}

TEST(BlockFeatureDetector, UnobservedShareOfTheRegion) {
  std::vector<Block> blocks = flatField();
  const BlockFeatureDetector d =
      detectorFor(BlockPattern::Unobserved, 2.5, 5.5, -1.5, 1.5);  // min_share 0.5
  EXPECT_FALSE(runDetector(d, blocks).present);
  for (const auto& [a, b] : std::vector<std::pair<int, int>>{{3, -1}, {3, 0}, {3, 1}, {4, -1}})
    removeBlock(blocks, a, b);
  EXPECT_FALSE(runDetector(d, blocks).present);  // 4 of 9 missing
  removeBlock(blocks, 4, 0);
  const BlockFeature f = runDetector(d, blocks);  // 5 of 9
  EXPECT_TRUE(f.present);
  EXPECT_TRUE(f.blocks.empty());
}

TEST(BlockFeatureDetector, HiddenBlocksCountAsMissing) {
  std::vector<Block> blocks = flatField();
  setHeight(blocks, 4, 0, 0.2);
  const BlockFeatureDetector d = detectorFor(BlockPattern::TallBlock, 2.5, 5.5, -1.5, 1.5);
  std::vector<bool> use(blocks.size(), true);
  use[indexOf(blocks, 4, 0)] = false;
  EXPECT_FALSE(d.detect(blocks, use, kCell, RobotFootprint{}).present);
  // Hiding a neighbour that would spoil it makes it appear.
  setHeight(blocks, 4, 1, 0.2);
  EXPECT_FALSE(runDetector(d, blocks).present);
  use.assign(blocks.size(), true);
  use[indexOf(blocks, 4, 1)] = false;
  EXPECT_EQ(d.detect(blocks, use, kCell, RobotFootprint{}).blocks, indicesOf(blocks, {{4, 0}}));
}

TEST(BlockFeatureDetector, NeighboursAreTakenFromTheBlocksOwnGridOnly) {
  // A second grid (e.g. a turned patch) overlapping the region: its blocks are no neighbours of
  // grid 0's blocks even where their indices match, so they neither spoil nor make a tall block.
  std::vector<Block> blocks = flatField();
  setHeight(blocks, 4, 0, 0.2);
  Block other = blocks[indexOf(blocks, 4, 1)];
  other.grid = 1;
  other.height = 0.5;
  blocks.push_back(other);
  const BlockFeatureDetector d = detectorFor(BlockPattern::TallBlock, 2.5, 5.5, -1.5, 1.5);
  EXPECT_EQ(runDetector(d, blocks).blocks,
            indicesOf(blocks, {{4, 0}}));  // indexOf finds grid 0's (4, 1) first
  // The lone grid-1 block has no observed neighbours in its grid: never a tall block either.
  BlockFeatureDetector one = d;
  one.min_neighbours = 1;
  EXPECT_EQ(runDetector(one, blocks).blocks, indicesOf(blocks, {{4, 0}}));
}
