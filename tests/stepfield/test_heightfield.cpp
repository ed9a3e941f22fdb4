#include <pcl_terrain/stepfield/heightfield.h>

#include <gtest/gtest.h>
#include <pcl/point_types.h>

#include <cmath>
#include <limits>
#include <stdexcept>

using pcl_terrain::CellStatistic;
using pcl_terrain::Heightfield;

TEST(Heightfield, PerCellMaxMeanCountAndMask) {
  pcl::PointCloud<pcl::PointXYZ> cloud;
  // Three points in cell (0,0), one in (2,1), one NaN; fixed extent 5 x 3 cells of 0.01 m.
  cloud.push_back({0.001f, 0.002f, 0.10f});
  cloud.push_back({0.005f, 0.008f, 0.20f});
  cloud.push_back({0.009f, 0.001f, 0.30f});
  cloud.push_back({0.025f, 0.015f, -0.05f});
  const float nan = std::numeric_limits<float>::quiet_NaN();
  cloud.push_back({nan, 0.f, 0.f});
  cloud.push_back({0.2f, 0.2f, 1.f});  // outside the extent
  Heightfield hf;
  hf.setResolution(0.01);
  hf.setExtent(0.0, 0.0, 0.05, 0.03);
  ASSERT_TRUE(hf.compute(cloud));
  EXPECT_EQ(hf.cols(), 5);
  EXPECT_EQ(hf.rows(), 3);
  const std::size_t c00 = hf.index(0, 0), c21 = hf.index(2, 1);
  EXPECT_EQ(hf.count(c00), 3u);
  EXPECT_NEAR(hf.maxHeight(c00), 0.30f, 1e-6);
  EXPECT_NEAR(hf.meanHeight(c00), 0.20f, 1e-6);
  EXPECT_NEAR(hf.minHeight(c00), 0.10f, 1e-6);
  EXPECT_NEAR(hf.height(c00, CellStatistic::MidRange), 0.20f, 1e-6);
  EXPECT_EQ(hf.count(c21), 1u);
  EXPECT_NEAR(hf.height(c21, CellStatistic::Max), -0.05f, 1e-6);
  EXPECT_EQ(hf.numObserved(), 2u);
  EXPECT_FALSE(hf.observed(hf.index(1, 0)));
  EXPECT_TRUE(std::isnan(hf.maxHeight(hf.index(1, 0))));
  const auto mask = hf.observedMask();
  EXPECT_EQ(mask[c00] + mask[c21], 2);
  ASSERT_EQ(hf.pointCells().size(), cloud.size());
  EXPECT_EQ(hf.pointCells()[3], static_cast<int>(c21));
  EXPECT_EQ(hf.pointCells()[4], -1);
  EXPECT_EQ(hf.pointCells()[5], -1);
}

TEST(Heightfield, AutoExtentCoversAllPointsOnSnappedOrigin) {
  pcl::PointCloud<pcl::PointXYZ> cloud;
  cloud.push_back({0.013f, -0.021f, 0.f});
  cloud.push_back({0.301f, 0.118f, 0.f});
  Heightfield hf;  // 6 mm default
  ASSERT_TRUE(hf.compute(cloud));
  EXPECT_NEAR(std::fmod(std::abs(hf.originX()), 0.006), 0.0, 1e-9);
  EXPECT_LE(hf.originX(), 0.013);
  EXPECT_GE(hf.originX() + hf.cols() * 0.006, 0.301);
  EXPECT_EQ(hf.numObserved(), 2u);
}

TEST(Heightfield, IndicesRestrictTheInput) {
  pcl::PointCloud<pcl::PointXYZ> cloud;
  cloud.push_back({0.f, 0.f, 1.f});
  cloud.push_back({0.001f, 0.001f, 2.f});
  pcl::Indices only_first{0};
  Heightfield hf;
  hf.setExtent(0, 0, 0.006, 0.006);
  ASSERT_TRUE(hf.compute(cloud, &only_first));
  EXPECT_EQ(hf.count(0), 1u);
  EXPECT_NEAR(hf.maxHeight(0), 1.f, 1e-6);
}

TEST(Heightfield, BadInputGivesFalseAndEmptyGrid) {
  Heightfield hf;
  pcl::PointCloud<pcl::PointXYZ> empty;
  EXPECT_FALSE(hf.compute(empty));
  EXPECT_TRUE(hf.empty());
  pcl::PointCloud<pcl::PointXYZ> far;
  far.push_back({0.f, 0.f, 0.f});
  far.push_back({1000.f, 1000.f, 0.f});  // would need ~2.8e10 cells
  EXPECT_FALSE(hf.compute(far));
  EXPECT_TRUE(hf.empty());
  EXPECT_THROW(hf.setResolution(0.0), std::invalid_argument);
  EXPECT_THROW(hf.setExtent(0, 0, -1, 1), std::invalid_argument);
}

TEST(Heightfield, PointsFarOutsideAFixedExtentAreSkippedNotCast) {
  // fuzz_bin found it: (x - origin) / resolution beyond the range of int was cast before the range
  // check (undefined behaviour). Such points, and NaN ones, are outside every cell.
  Heightfield h;
  h.setResolution(0.1);
  h.setExtent(0.0, 0.0, 1.0, 1.0);
  int ix = -7, iy = -7;
  EXPECT_FALSE(h.cellOf(1e30, 0.5, ix, iy));
  EXPECT_FALSE(h.cellOf(0.5, -1e30, ix, iy));
  EXPECT_FALSE(h.cellOf(std::numeric_limits<double>::quiet_NaN(), 0.5, ix, iy));
  pcl::PointCloud<pcl::PointXYZ> cloud;
  cloud.push_back({0.55f, 0.55f, 0.2f});
  cloud.push_back({3e38f, 0.5f, 9.0f});
  cloud.push_back({0.5f, -3e38f, 9.0f});
  ASSERT_TRUE(h.compute(cloud));
  ASSERT_TRUE(h.cellOf(0.55, 0.55, ix, iy));
  EXPECT_EQ(ix, 5);
  EXPECT_EQ(iy, 5);
  std::size_t observed = 0;
  for (std::size_t i = 0; i < static_cast<std::size_t>(h.cols()) * h.rows(); ++i)
    observed += h.observed(i);
  EXPECT_EQ(observed, 1u);
}
