#include <pcl_terrain/hough/plane_hough_space.h>

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

using namespace pcl_terrain;

TEST(PlaneHoughSpace, SeedDefaultsGiveTheSeedsAxes) {
  HoughSpaceSettings p;  // 9 deg, rho_x [-45, 18], rho_y [-45, 45], d [-1, 2) at 0.1
  PlaneHoughSpace space(p);
  EXPECT_EQ(space.numRhoX(), 8);   // -45 ... 18 in 9 deg steps
  EXPECT_EQ(space.numRhoY(), 11);  // -45 ... 45
  EXPECT_EQ(space.numDistanceBins(), 30);
  EXPECT_EQ(space.numBins(), 8u * 11u * 30u);
  EXPECT_NEAR(rad2deg(space.rhoX(0)), -45.0, 1e-9);
  EXPECT_NEAR(rad2deg(space.rhoX(7)), 18.0, 1e-9);
  EXPECT_EQ(space.rhoXIndex(0.0), 5);
  EXPECT_EQ(space.rhoYIndex(0.0), 5);
}

TEST(PlaneHoughSpace, ZeroIsAlwaysASample) {
  for (double res : {1.0, 7.0, 13.0, 15.0, 45.0}) {
    HoughSpaceSettings p;
    p.angular_resolution = deg2rad(res);
    PlaneHoughSpace space(p);
    ASSERT_GE(space.rhoXIndex(0.0), 0) << res;
    EXPECT_NEAR(space.rhoX(space.rhoXIndex(0.0)), 0.0, 1e-12) << res;
    ASSERT_GE(space.rhoYIndex(0.0), 0) << res;
  }
  HoughSpaceSettings p;
  p.angular_resolution = deg2rad(45.0);
  PlaneHoughSpace coarse(p);
  EXPECT_EQ(coarse.numRhoX(), 2);  // -45, 0 (18 is not a multiple of 45)
  EXPECT_EQ(coarse.numRhoY(), 3);  // -45, 0, 45
}

TEST(PlaneHoughSpace, DistanceBinEdges) {
  PlaneHoughSpace space;
  EXPECT_EQ(space.distanceBin(-1.0f), 0);
  EXPECT_EQ(space.distanceBin(-1.0001f), -1);
  EXPECT_EQ(space.distanceBin(-0.95f), 0);
  EXPECT_EQ(space.distanceBin(1.99f), 29);
  EXPECT_EQ(space.distanceBin(2.0f), -1);
  EXPECT_NEAR(space.distanceBinCenter(0), -0.95, 1e-12);
}

TEST(PlaneHoughSpace, NormalsAreUnitAndSignsFollowTheConvention) {
  PlaneHoughSpace space;
  for (int iy = 0; iy < space.numRhoY(); ++iy)
    for (int ix = 0; ix < space.numRhoX(); ++ix)
      EXPECT_NEAR(space.normal(ix, iy).norm(), 1.0f, 1e-6f);
  // rho_x > 0: normal tilted forward, i.e. the plane falls away ahead (downhill).
  const Eigen::Vector3f n = planeNormal(static_cast<float>(deg2rad(18.0)), 0.f);
  EXPECT_GT(n.x(), 0.f);
  EXPECT_NEAR(n.y(), 0.f, 1e-7f);
  // A floor 0.5 m below the sensor lies at d = -0.5 for rho = (0, 0).
  const Eigen::Vector3f up = planeNormal(0.f, 0.f);
  EXPECT_FLOAT_EQ(up.dot(Eigen::Vector3f(3.f, -1.f, -0.5f)), -0.5f);
}

TEST(PlaneHoughSpace, FloorPointsPeakInTheFloorBin) {
  PlaneHoughSpace space;
  std::vector<float> x, y, z;
  for (int i = 0; i < 100; ++i) {
    x.push_back(1.f + 0.03f * i);
    y.push_back(-1.f + 0.02f * i);
    z.push_back(-0.45f);
  }
  space.vote(x.data(), y.data(), z.data(), x.size());
  const HoughBin top = space.maxBin();
  EXPECT_EQ(top.rho_x_index, space.rhoXIndex(0.0));
  EXPECT_EQ(top.rho_y_index, space.rhoYIndex(0.0));
  EXPECT_EQ(top.distance_index, space.distanceBin(-0.45f));
  EXPECT_EQ(space.count(top), 100u);
}

TEST(PlaneHoughSpace, RejectsImpossibleParameters) {
  HoughSpaceSettings p;
  p.angular_resolution = 0.0;
  EXPECT_THROW(PlaneHoughSpace{p}, std::invalid_argument);
  p = HoughSpaceSettings();
  p.d_min = 2.0;
  p.d_max = -1.0;
  EXPECT_THROW(PlaneHoughSpace{p}, std::invalid_argument);
  p = HoughSpaceSettings();
  p.rho_x_max = deg2rad(95.0);
  EXPECT_THROW(PlaneHoughSpace{p}, std::invalid_argument);
  p = HoughSpaceSettings();
  p.rho_x_min = deg2rad(3.0);
  p.rho_x_max = deg2rad(5.0);  // no multiple of 9 deg inside
  EXPECT_THROW(PlaneHoughSpace{p}, std::invalid_argument);
}
