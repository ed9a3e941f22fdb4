#include <pcl_terrain/stepfield/masked_sobel.h>

#include <gtest/gtest.h>
#include <pcl/point_types.h>

using pcl_terrain::EdgeImage;
using pcl_terrain::Heightfield;
using pcl_terrain::MaskedSobel;

namespace {
// One point per 6 mm cell on a 40 x 20 cell patch; height(ix) chosen by the caller, cells
// with height < -1 left unobserved.
template <typename F>
Heightfield makeField(F height) {
  pcl::PointCloud<pcl::PointXYZ> cloud;
  for (int iy = 0; iy < 20; ++iy)
    for (int ix = 0; ix < 40; ++ix) {
      const float h = height(ix, iy);
      if (h < -1.f) continue;
      cloud.push_back({(ix + 0.5f) * 0.006f, (iy + 0.5f) * 0.006f, h});
    }
  Heightfield hf;
  hf.setExtent(0, 0, 40 * 0.006, 20 * 0.006);
  EXPECT_TRUE(hf.compute(cloud));
  return hf;
}
}  // namespace

TEST(MaskedSobel, StepBetweenObservedCellsGivesEdgeOfStepHeight) {
  const Heightfield hf = makeField([](int ix, int) { return ix < 20 ? 0.f : 0.1f; });
  MaskedSobel sobel;
  EdgeImage e;
  ASSERT_TRUE(sobel.compute(hf, e));
  for (int iy = 1; iy < 19; ++iy) {
    EXPECT_NEAR(e.strength[hf.index(19, iy)], 0.1f, 1e-5);
    EXPECT_NEAR(e.strength[hf.index(20, iy)], 0.1f, 1e-5);
    EXPECT_EQ(e.edge[hf.index(18, iy)], 0);
    EXPECT_EQ(e.edge[hf.index(21, iy)], 0);
  }
  EXPECT_EQ(e.edge_cells.size(), 2u * 20u);
}

TEST(MaskedSobel, OcclusionBoundaryInventsNoEdge) {
  // A 0.3 m plateau whose far side (ix >= 20) and a hole were never observed: only the real
  // step at ix = 10 | 11 may give edges.
  const Heightfield hf = makeField([](int ix, int iy) {
    if (ix >= 20 || (ix >= 13 && ix <= 16 && iy >= 5 && iy <= 9)) return -2.f;
    return ix <= 10 ? 0.f : 0.3f;
  });
  MaskedSobel sobel;
  EdgeImage e;
  ASSERT_TRUE(sobel.compute(hf, e));
  for (int c : e.edge_cells) {
    const int ix = c % hf.cols();
    EXPECT_TRUE(ix == 10 || ix == 11) << "edge at ix " << ix;
  }
  EXPECT_EQ(e.edge_cells.size(), 2u * 20u);
  // An unmasked Sobel (unobserved = 0 m) would fire along ix 19 | 20 and around the hole.
  for (int iy = 0; iy < 20; ++iy) EXPECT_EQ(e.strength[hf.index(19, iy)], 0.f);
}

TEST(MaskedSobel, ThresholdAndEmptyInput) {
  const Heightfield hf = makeField([](int ix, int) { return ix < 20 ? 0.f : 0.02f; });
  MaskedSobel sobel;  // 25 mm default: a 20 mm step is below it
  EdgeImage e;
  ASSERT_TRUE(sobel.compute(hf, e));
  EXPECT_TRUE(e.edge_cells.empty());
  sobel.setThreshold(0.015);
  ASSERT_TRUE(sobel.compute(hf, e));
  EXPECT_EQ(e.edge_cells.size(), 40u);
  EXPECT_FALSE(sobel.compute(Heightfield(), e));
  EXPECT_TRUE(e.edge_cells.empty());
  EXPECT_THROW(sobel.setThreshold(-1.0), std::invalid_argument);
}
