// buildDtm: a tilted plane's heights at UTM coordinates, the extent on whole cells, nodata beyond
// the search radius, and refusals.
#include <pcl_terrain/ground/dtm_raster.h>

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

namespace {

constexpr double kEast = 512000.0, kNorth = 5400000.0;  // UTM corner of the test tile [m]

double plane(double x, double y) {
  return 250.0 + 0.05 * (x - kEast) - 0.03 * (y - kNorth);
}

TEST(DtmRaster, TiltedPlaneAtUtmWithAGap) {
  constexpr std::uint32_t kSeed = 7;
  SCOPED_TRACE("seed " + std::to_string(kSeed));
  std::mt19937 rng(kSeed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  // A point every ~0.5 m over 40 x 30 m, but none in a 12 x 12 m square (a building).
  std::vector<Eigen::Vector3d> ground;
  for (int i = 0; i < 80; ++i)
    for (int j = 0; j < 60; ++j) {
      const double x = kEast + 0.2 + 0.49 * (i + u(rng)), y = kNorth + 0.2 + 0.49 * (j + u(rng));
      if (x > kEast + 14 && x < kEast + 26 && y > kNorth + 9 && y < kNorth + 21) continue;
      ground.emplace_back(x, y, plane(x, y));
    }
  pcl_terrain::DtmSettings settings;
  settings.cell_size = 2.0;  // radius 6 m
  pcl_terrain::DtmRaster dtm;
  std::string error;
  ASSERT_TRUE(pcl_terrain::buildDtm(ground, settings, dtm, error)) << error;
  // The extent: the points' bounds widened to multiples of 2 m.
  EXPECT_DOUBLE_EQ(dtm.west, kEast);
  EXPECT_DOUBLE_EQ(dtm.north, kNorth + 30.0);
  EXPECT_EQ(dtm.width, 20);
  EXPECT_EQ(dtm.height, 15);
  double gt[6];
  dtm.geotransform(gt);
  EXPECT_DOUBLE_EQ(gt[0], kEast);
  EXPECT_DOUBLE_EQ(gt[3], kNorth + 30.0);
  EXPECT_DOUBLE_EQ(gt[1], 2.0);
  EXPECT_DOUBLE_EQ(gt[5], -2.0);
  // Where points surround the cell (6 m from the borders and the gap) the inverse-distance mean
  // of a plane is the plane to a few cm; next to them, points on one side only bias it by up to
  // the slope (0.058) times the radius (6 m).
  double worst_inside = 0.0, worst = 0.0;
  for (int row = 0; row < dtm.height; ++row)
    for (int col = 0; col < dtm.width; ++col) {
      const float v = dtm.heights[std::size_t(row) * dtm.width + col];
      ASSERT_FALSE(std::isnan(v)) << "every cell has ground within 6 m";
      const Eigen::Vector2d c = dtm.centre(col, row);
      const double e = std::abs(v - plane(c.x(), c.y()));
      worst = std::max(worst, e);
      const double x = c.x() - kEast, y = c.y() - kNorth;
      const bool near_gap = x > 8 && x < 32 && y > 3 && y < 27;
      if (x > 6 && x < 34 && y > 6 && y < 24 && !near_gap) worst_inside = std::max(worst_inside, e);
    }
  EXPECT_LT(worst_inside, 0.05);
  EXPECT_LT(worst, 0.35);
  // The gap is 12 m wide: with a 4 m radius its centre is out of reach (nodata).
  const int col = static_cast<int>((kEast + 20.0 - dtm.west) / 2.0),
            row = static_cast<int>((dtm.north - (kNorth + 15.0)) / 2.0);
  settings.search_radius = 4.0;
  ASSERT_TRUE(pcl_terrain::buildDtm(ground, settings, dtm, error)) << error;
  EXPECT_TRUE(std::isnan(dtm.heights[std::size_t(row) * dtm.width + col]));
  EXPECT_FALSE(std::isnan(dtm.heights[0]));
}

TEST(DtmRaster, RefusesNoPointsTooLargeAndBadSettings) {
  pcl_terrain::DtmRaster dtm;
  std::string error;
  pcl_terrain::DtmSettings settings;
  EXPECT_FALSE(pcl_terrain::buildDtm({}, settings, dtm, error));
  EXPECT_NE(error.find("no ground point"), std::string::npos) << error;
  settings.max_cells = 100;
  EXPECT_FALSE(pcl_terrain::buildDtm({{0, 0, 0}, {50, 50, 1}}, settings, dtm, error));
  EXPECT_NE(error.find("exceeds"), std::string::npos) << error;
  EXPECT_TRUE(dtm.heights.empty());
  settings.cell_size = 0.0;
  EXPECT_THROW(settings.validate(), std::invalid_argument);
}

}  // namespace
