// Multi-view fusion of histograms: average, minimum, subtraction.
#include <pcl_terrain/texton/view_fusion.h>

#include <gtest/gtest.h>

using namespace pcl_terrain::texton;

TEST(ViewFusion, AverageMinimumSubtraction) {
  const std::vector<std::vector<float>> v = {{0.6f, 0.4f, 0.0f}, {0.2f, 0.4f, 0.4f}};
  const auto avg = fuseViews(v, Fusion::Average);
  EXPECT_NEAR(avg[0], 0.4f, 1e-6);
  EXPECT_NEAR(avg[2], 0.2f, 1e-6);
  const auto mn = fuseViews(v, Fusion::Minimum);  // {0.2, 0.4, 0} renormalised
  EXPECT_NEAR(mn[0], 0.2f / 0.6f, 1e-6);
  EXPECT_NEAR(mn[1], 0.4f / 0.6f, 1e-6);
  EXPECT_NEAR(mn[2], 0.0f, 1e-6);
  const auto sub = fuseViews(v, Fusion::Subtraction);  // {0.4, 0, 0.4} renormalised
  EXPECT_NEAR(sub[0], 0.5f, 1e-6);
  EXPECT_NEAR(sub[1], 0.0f, 1e-6);
  EXPECT_EQ(fuseViews({v[0]}, Fusion::Subtraction), v[0]);  // one view passes through
  EXPECT_THROW(fuseViews({{1.0f}, {0.5f, 0.5f}}, Fusion::Average), std::invalid_argument);
}
