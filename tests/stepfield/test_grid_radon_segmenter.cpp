#include "stepfield_scene.h"

#include <pcl_terrain/stepfield/grid_radon_segmenter.h>

#include <gtest/gtest.h>

#include <cstdio>

using namespace pcl_terrain;
using namespace pcl_terrain::stepfield_test;

namespace {

Scene singlePatch(double theta_deg, double ox, double oy, std::uint32_t seed) {
  return onePatchScene(GridPose{theta_deg * kDeg, ox, oy, 0.09}, seed);
}
}  // namespace

TEST(GridRadonSegmenter, RecoversGridOnDenseStepfieldsAtManyPoses) {
  const double poses[][3] = {{0.0, 0.0, 0.0},      {0.6, 0.03, 0.07},  {12.0, 0.045, 0.012},
                             {25.0, 0.072, 0.078}, {44.5, 0.08, 0.0},  {61.0, 0.01, 0.05},
                             {78.0, 0.06, 0.02},   {89.4, 0.02, 0.085}};
  int k = 0;
  for (const auto& pose : poses) {
    const std::uint32_t seed = 100 + k++;
    const Scene scene = singlePatch(pose[0], pose[1], pose[2], seed);
    DenseSampling ds;
    auto cloud = sampleDense(scene, ds, seed).makeShared();
    GridRadonSegmenter<pcl::PointXYZ> seg;
    seg.setInputCloud(cloud);
    std::vector<pcl::PointIndices> regions;
    ASSERT_TRUE(seg.segment(regions)) << "seed " << seed;
    ASSERT_FALSE(seg.getGrids().empty());
    const GridPoseError e = compareGrids(seg.getGrids()[0].pose, scene.patches[0].grid, {0.8, 0.0});
    EXPECT_LE(e.theta, 1.0 * kDeg) << "seed " << seed << " theta " << pose[0];
    EXPECT_LE(e.offset, 0.006) << "seed " << seed << " theta " << pose[0];
    // A single patch: the first region holds most of the points.
    EXPECT_GT(regions[0].indices.size(), cloud->size() * 7 / 10) << "seed " << seed;
  }
}

TEST(GridRadonSegmenter, SegmentsTwoPatchesThatAreNotWholeCellsApart) {
  Scene scene;
  Patch left, right;
  left.grid = GridPose{10 * kDeg, 0.02, 0.03, 0.09};
  left.y_min = 0.0;
  right.grid = GridPose{37 * kDeg, 0.065, 0.01, 0.09};
  right.y_max = 0.0;
  fillRandomHeights(left, 11);
  fillRandomHeights(right, 12);
  scene.patches = {left, right};
  DenseSampling ds;
  ds.holes = 6;
  auto cloud = sampleDense(scene, ds, 13).makeShared();
  GridRadonSegmenter<pcl::PointXYZ> seg;
  seg.setInputCloud(cloud);
  std::vector<pcl::PointIndices> regions;
  ASSERT_TRUE(seg.segment(regions));
  for (const GridHypothesis& g : seg.getGrids())
    std::printf("grid theta %.2f deg offsets %.4f %.4f support %zu cells %zu votes %u\n",
                g.pose.theta / kDeg, g.pose.offset_x, g.pose.offset_y, g.support, g.region_cells,
                g.peak.votes);
  ASSERT_GE(seg.getGrids().size(), 2u);
  ASSERT_EQ(regions.size(), seg.getGrids().size());
  // Match each true patch to a found grid and check its region is mostly that patch.
  for (int p = 0; p < 2; ++p) {
    int match = -1;
    for (std::size_t g = 0; g < seg.getGrids().size(); ++g) {
      const GridPoseError e =
          compareGrids(seg.getGrids()[g].pose, scene.patches[p].grid, {0.8, p == 0 ? 0.3 : -0.3});
      if (e.theta <= 1.0 * kDeg && e.offset <= 0.006) match = static_cast<int>(g);
    }
    ASSERT_GE(match, 0) << "patch " << p << " not found";
    std::size_t inside = 0;
    for (int i : regions[match].indices) inside += (p == 0) == ((*cloud)[i].y >= 0.f);
    EXPECT_GT(inside, regions[match].indices.size() * 85 / 100) << "patch " << p;
    EXPECT_GT(regions[match].indices.size(), cloud->size() / 4) << "patch " << p;
  }
}

TEST(GridRadonSegmenter, BadInputGivesFalseAndEmptyResults) {
  GridRadonSegmenter<pcl::PointXYZ> seg;
  std::vector<pcl::PointIndices> regions(3);
  EXPECT_FALSE(seg.segment(regions));  // no input at all
  EXPECT_TRUE(regions.empty());
  auto empty = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  seg.setInputCloud(empty);
  EXPECT_FALSE(seg.segment(regions));
  // A flat floor: a heightfield but no edges, so no grid.
  Scene floor;
  auto flat = sampleDense(floor, DenseSampling(), 1).makeShared();
  seg.setInputCloud(flat);
  EXPECT_FALSE(seg.segment(regions));
  EXPECT_TRUE(regions.empty());
  EXPECT_TRUE(seg.getGrids().empty());
  EXPECT_FALSE(seg.getHeightfield().empty());
  EXPECT_TRUE(seg.getEdges().edge_cells.empty());
  // A cell that is not a whole number of heightfield cells.
  auto cloud = sampleDense(singlePatch(20, 0.01, 0.02, 5), DenseSampling(), 5).makeShared();
  seg.setInputCloud(cloud);
  seg.setGridCellSize(0.1);
  EXPECT_FALSE(seg.segment(regions));
  seg.setGridCellSize(0.09);
  EXPECT_TRUE(seg.segment(regions));
  EXPECT_THROW(seg.setGridCellSize(-1), std::invalid_argument);
  EXPECT_THROW(seg.setThetaStep(0), std::invalid_argument);
  EXPECT_THROW(seg.setMaxGrids(0), std::invalid_argument);
  // The first-pass accumulator is exposed for viewing: 90 slices of 15 x 15.
  ASSERT_TRUE(seg.getTransform());
  EXPECT_EQ(seg.getTransform()->numTheta(), 90);
  EXPECT_EQ(seg.getTransform()->slice(0).size(), 225u);
}
