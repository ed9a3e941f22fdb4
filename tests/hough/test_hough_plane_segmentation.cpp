#include <pcl_terrain/hough/hough_plane_segmentation.h>

#include "classifier_fixtures.h"
#include "pcl_ransac_plane.h"

#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>

#include <gtest/gtest.h>

#include <algorithm>

using namespace pcl_terrain;
using namespace pcl_terrain::test;
namespace syn = pcl_terrain::synthetic;

namespace {
double angleBetween(const pcl::ModelCoefficients& a, const pcl::ModelCoefficients& b) {
  const Eigen::Vector3d na(a.values[0], a.values[1], a.values[2]);
  const Eigen::Vector3d nb(b.values[0], b.values[1], b.values[2]);
  return std::acos(std::min(1.0, std::abs(na.normalized().dot(nb.normalized()))));
}
}  // namespace

// The same call sequence as pcl::SACSegmentation, on the same cloud: planes and inliers agree.
TEST(HoughPlaneSegmentation, AgreesWithRansacOnAClutteredFloor) {
  const syn::SensorSpec s = tofSensor();
  auto cloud = syn::renderHeightField(syn::clutterScene(0.5f, 8), s, kSeed, /*sensor_frame=*/true)
                   .makeShared();

  pcl::PointIndices ransac_inliers;
  pcl::ModelCoefficients ransac_plane;
  pcl_terrain::test::pclRansacPlane(cloud, 0.05, ransac_inliers, ransac_plane);

  HoughPlaneSegmentation<pcl::PointXYZ> hough;
  hough.setParameters(paramsFor(0.5f, 9.0));
  hough.setDistanceThreshold(0.05);
  hough.setInputCloud(cloud);
  pcl::PointIndices hough_inliers;
  pcl::ModelCoefficients hough_plane;
  hough.segment(hough_inliers, hough_plane);

  ASSERT_EQ(hough_plane.values.size(), 4u);
  ASSERT_EQ(ransac_plane.values.size(), 4u);
  EXPECT_LT(rad2deg(angleBetween(hough_plane, ransac_plane)), 1.0);
  // Same orientation convention up to sign: compare the plane offsets after aligning normals.
  const float sign = (hough_plane.values[2] * ransac_plane.values[2] > 0) ? 1.f : -1.f;
  EXPECT_NEAR(hough_plane.values[3], sign * ransac_plane.values[3], 0.02);
  std::vector<int> common;
  std::set_intersection(hough_inliers.indices.begin(), hough_inliers.indices.end(),
                        ransac_inliers.indices.begin(), ransac_inliers.indices.end(),
                        std::back_inserter(common));
  EXPECT_GT(common.size(), 0.95 * ransac_inliers.indices.size());
  EXPECT_GT(common.size(), 0.95 * hough_inliers.indices.size());
}

TEST(HoughPlaneSegmentation, CoefficientsAreInTheInputFrame) {
  const syn::SensorSpec s = tofSensor();  // looking 20 deg down
  auto cloud = syn::renderHeightField(syn::floorScene(0.5f), s, kSeed, true).makeShared();
  HoughPlaneSegmentation<pcl::PointXYZ> hough;
  hough.setParameters(paramsFor(0.5f, 9.0));
  hough.setInputCloud(cloud);
  pcl::PointIndices inliers;
  pcl::ModelCoefficients plane;
  hough.segment(inliers, plane);
  ASSERT_EQ(plane.values.size(), 4u);
  // Every inlier satisfies the returned equation within the threshold, in the sensor frame.
  for (int i : inliers.indices) {
    const auto& p = (*cloud)[i];
    EXPECT_LE(std::abs(plane.values[0] * p.x + plane.values[1] * p.y + plane.values[2] * p.z +
                       plane.values[3]),
              0.05f + 1e-5f);
  }
  // Seen from a sensor pitched down 20 deg, "up" leans back by 20 deg: n_sensor = (-sin 20, 0, cos
  // 20).
  EXPECT_NEAR(std::atan2(plane.values[0], plane.values[2]), -deg2rad(20.0), deg2rad(0.5));
  EXPECT_GT(inliers.indices.size(), cloud->size() * 3 / 4);
}

TEST(HoughPlaneSegmentation, EmptyOutputsWithoutAPlane) {
  auto empty = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  HoughPlaneSegmentation<pcl::PointXYZ> hough;
  hough.setInputCloud(empty);
  pcl::PointIndices inliers;
  pcl::ModelCoefficients plane;
  plane.values = {1, 2, 3, 4};
  hough.segment(inliers, plane);
  EXPECT_TRUE(inliers.indices.empty());
  EXPECT_TRUE(plane.values.empty());
}
