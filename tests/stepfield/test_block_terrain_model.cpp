#include "stepfield_scene.h"

#include <pcl_terrain/stepfield/block_terrain_model.h>
#include <pcl_terrain/stepfield/grid_radon_segmenter.h>
#include <pcl_terrain/stepfield/height_levels.h>

#include <gtest/gtest.h>

using namespace pcl_terrain;
using namespace pcl_terrain::stepfield_test;

namespace {}

TEST(HeightLevels, NearestLevelAndTableIScoring) {
  const HeightLevels levels;  // 50, 100, 200, 300, 400 mm
  EXPECT_EQ(levels.classify(0.074), 0);
  EXPECT_EQ(levels.classify(0.076), 1);
  EXPECT_NEAR(levels.level(0.26), 0.3, 1e-12);
  EXPECT_EQ(levels.classify(std::nan("")), -1);
  EXPECT_NEAR(levels.level(-1.0), 0.05, 1e-12);
  EXPECT_THROW(HeightLevels(std::vector<double>{}), std::invalid_argument);
  const LevelScore s =
      scoreLevels(levels, {0.05, 0.09, 0.21, 0.16, 0.3}, {0.05, 0.05, 0.2, 0.3, 0.0});
  EXPECT_EQ(s.blocks, 5u);
  EXPECT_EQ(s.correct, 2u);         // 0.05 and 0.2
  EXPECT_EQ(s.lowest_as_next, 1u);  // 50 mm seen as 100 mm
  EXPECT_EQ(s.other, 2u);           // 0.3 seen as 0.2, and a floor "block" (truth on no level)
}

TEST(BlockTerrainModel, BlockHeightsMatchTruthOnAKnownGrid) {
  const Scene scene = onePatchScene(GridPose{18 * kDeg, 0.033, 0.061, 0.09}, 21);
  const Patch& p = scene.patches[0];
  DenseSampling ds;
  ds.noise = 0.004;
  const auto cloud = sampleDense(scene, ds, 22);
  Heightfield hf;
  ASSERT_TRUE(hf.compute(cloud));
  BlockTerrainModel model;
  std::vector<Block> blocks;
  const std::size_t n = model.compute(hf, p.grid, nullptr, 0, blocks);
  // 1.2 m x 1.2 m of 90 mm cells: about 178 cells, minus edge fragments and holes.
  EXPECT_GT(n, 100u);
  const HeightLevels levels;
  std::size_t correct = 0;
  for (const Block& b : blocks) {
    const double truth = scene.heightAt(b.centre.x(), b.centre.y());
    EXPECT_NEAR(b.height, truth, 0.02) << "block " << b.a << "," << b.b;
    correct += levels.classify(b.height) == levels.classify(truth);
    EXPECT_LE(b.spread, model.getMaxSpread());
    EXPECT_GE(b.support, model.getMinSupport());
    EXPECT_NEAR(b.theta, p.grid.theta, 1e-12);
  }
  EXPECT_EQ(correct, blocks.size());
}

TEST(BlockTerrainModel, DropsSparseAndMixedCells) {
  const Scene scene = onePatchScene(GridPose{0.0, 0.0, 0.0, 0.09}, 31);
  const Patch& p = scene.patches[0];
  const auto cloud = sampleDense(scene, DenseSampling(), 32);
  Heightfield hf;
  ASSERT_TRUE(hf.compute(cloud));
  BlockTerrainModel model;
  std::vector<Block> aligned, skew;
  model.compute(hf, p.grid, nullptr, 0, aligned);
  // Half a cell off, every cell straddles four posts: the spread test must reject nearly all.
  model.compute(hf, GridPose{0.0, 0.045, 0.045, 0.09}, nullptr, 0, skew);
  EXPECT_LT(skew.size(), aligned.size() / 3);
  model.setMinSupport(100000);
  std::vector<Block> none;
  EXPECT_EQ(model.compute(hf, p.grid, nullptr, 0, none), 0u);
  EXPECT_EQ(model.compute(Heightfield(), p.grid, nullptr, 0, none), 0u);
  EXPECT_THROW(model.setMaxSpread(-0.1), std::invalid_argument);
  EXPECT_THROW(model.setEdgeWeight(1.5), std::invalid_argument);
}

TEST(BlockTerrainModel, EndToEndFromTheSegmentersGrid) {
  const Scene scene = onePatchScene(GridPose{33 * kDeg, 0.051, 0.012, 0.09}, 41);
  auto cloud = sampleDense(scene, DenseSampling(), 42).makeShared();
  GridRadonSegmenter<pcl::PointXYZ> seg;
  seg.setInputCloud(cloud);
  std::vector<pcl::PointIndices> regions;
  ASSERT_TRUE(seg.segment(regions));
  BlockTerrainModel model;
  std::vector<Block> blocks;
  for (std::size_t g = 0; g < seg.getGrids().size(); ++g)
    model.compute(seg.getHeightfield(), seg.getGrids()[g].pose, &seg.getCellLabels(), int(g),
                  blocks);
  ASSERT_GT(blocks.size(), 80u);
  std::vector<double> est, truth;
  for (const Block& b : blocks) {
    est.push_back(b.height);
    truth.push_back(scene.heightAt(b.centre.x(), b.centre.y()));
  }
  const LevelScore s = scoreLevels(HeightLevels(), est, truth);
  EXPECT_GE(s.correctRate(), 0.95) << s.correct << " / " << s.blocks;
}
