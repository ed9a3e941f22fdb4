// The classifier's refined plane on the SemanticKITTI road ahead (2-20 m, 4 m either side) agrees
// with PCL's RANSAC plane on the same points: the seed's single refit within half a bin left these
// roads at 70-80 % of their 1.6-2.6 deg tilt (issue 12). Skips when ../shared/data is absent.
#include <pcl_terrain/common/cloud_io.h>
#include <pcl_terrain/hough/hough_plane_classifier.h>

#include "pcl_ransac_plane.h"

#include <pcl/ModelCoefficients.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include "support/test_files.h"

using namespace pcl_terrain;

TEST(RefinementOnKitti, RoadTiltAgreesWithRansac) {
  const std::string dir =
      pcl_terrain::test::sharedDataPath("pointclouds/semantickitti_open3dml_demo/points/");
  // Scan 000700 is not sensor-centred (tests/apps/test_real_data.cpp).
  const struct {
    const char* name;
    float dx, dy;
  } scans[] = {{"000750", 0.f, 0.f}, {"000700", 1.5f, -99.75f}};
  for (const auto& s : scans) {
    pcl::PointCloud<pcl::PointXYZ> cloud;
    std::string error;
    if (!std::filesystem::exists(dir + s.name + ".npy"))
      GTEST_SKIP() << "real data not present at " << dir;
    ASSERT_TRUE(io::loadCloud(dir + s.name + ".npy", cloud, error)) << error;
    auto road = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    for (auto p : cloud) {
      p.x -= s.dx;
      p.y -= s.dy;
      if (p.x >= 2.f && p.x <= 20.f && std::abs(p.y) <= 4.f) road->push_back(p);
    }
    HoughClassifierSettings params;  // paper preset, 9 deg, KITTI's distance axis
    params.mount.height = 1.73;
    params.space.d_min = -2.5;
    params.space.d_max = 0.5;
    HoughPlaneClassifier<pcl::PointXYZ> classifier(params);
    classifier.setInputCloud(road);
    TerrainClassification r;
    ASSERT_TRUE(classifier.classify(r)) << r.error;
    pcl::PointIndices inliers;
    pcl::ModelCoefficients c;
    pcl_terrain::test::pclRansacPlane(road, 0.1, inliers, c);
    ASSERT_EQ(c.values.size(), 4u);
    const Eigen::Vector3d n = Eigen::Vector3d(c.values[0], c.values[1], c.values[2]).normalized();
    const Eigen::Vector3d m = r.plane.normal();
    const double angle = rad2deg(std::acos(std::min(1.0, std::abs(n.dot(m)))));
    std::cout << "[ refinement ] " << s.name << ": Hough " << rad2deg(r.plane.inclination())
              << " deg, RANSAC " << rad2deg(std::acos(std::abs(n.z()))) << " deg, normals " << angle
              << " deg apart\n";
    EXPECT_LT(angle, 0.3) << s.name;
  }
}
