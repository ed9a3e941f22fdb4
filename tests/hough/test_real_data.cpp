// End-to-end on two real SemanticKITTI Velodyne scans (../shared/data, read in place, never
// copied): with the sensor 1.73 m above the road and a distance axis that contains it, the road
// ahead is passable floor and the drivable-plane points match the ground classes.
#include <pcl_terrain/common/cloud_io.h>
#include <pcl_terrain/hough/hough_plane_classifier.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include "support/test_files.h"

using namespace pcl_terrain;

namespace {
std::string dataDir() {
  return pcl_terrain::test::sharedDataPath("pointclouds/semantickitti_open3dml_demo");
}

bool isGround(int label) {
  return label == 9 || label == 10 || label == 11 || label == 12 || label == 17;
}

struct Scores {
  double precision = 0, recall = 0, f1 = 0;
  std::size_t ground = 0, labelled = 0;
};

struct ScanCase {
  const char* name;
  float offset_x, offset_y;  // subtracted to put the sensor at the origin [m]
};

// Scan 000700 is not sensor-centred (SOURCE.md: "about (+2, -98) m"). (1.5, -99.75) is the centre
// of the disk without returns around the sensor, found by a 0.25 m grid search over that area.
const ScanCase kScans[] = {{"000750", 0.f, 0.f}, {"000700", 1.5f, -99.75f}};

HoughClassifierSettings kittiParameters() {
  HoughClassifierSettings p;
  p.mount.height = 1.73;  // KITTI's Velodyne above the road
  p.space.d_min = -2.5;   // the seed's [-1, 2) m range is for a sensor < 1 m up
  p.space.d_max = 0.5;
  return p;
}

class RealScan : public ::testing::TestWithParam<ScanCase> {};

TEST_P(RealScan, RoadAheadIsPassableFloorAndLabelsMatchGround) {
  const ScanCase scan = GetParam();
  const std::string points = dataDir() + "/points/" + scan.name + ".npy";
  const std::string labels = dataDir() + "/labels/" + scan.name + ".npy";
  if (!std::filesystem::exists(points) || !std::filesystem::exists(labels))
    GTEST_SKIP() << "real data not present at " << dataDir();

  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  std::vector<std::int32_t> truth;
  std::string error;
  ASSERT_TRUE(io::loadCloud(points, *cloud, error)) << error;
  ASSERT_TRUE(io::loadNpyInt32(labels, truth, error)) << error;
  ASSERT_EQ(truth.size(), cloud->size());
  for (auto& p : *cloud) {
    p.x -= scan.offset_x;
    p.y -= scan.offset_y;
  }
  // The road ahead: 2-20 m forward, 4 m either side.
  auto roi = std::make_shared<pcl::Indices>();
  for (int i = 0; i < static_cast<int>(cloud->size()); ++i) {
    const auto& p = (*cloud)[i];
    if (p.x >= 2.f && p.x <= 20.f && std::abs(p.y) <= 4.f) roi->push_back(i);
  }
  HoughPlaneClassifier<pcl::PointXYZ> classifier(kittiParameters());
  classifier.setInputCloud(cloud);
  classifier.setIndices(roi);
  TerrainClassification r;
  ASSERT_TRUE(classifier.classify(r)) << r.error;
  // The refined plane follows the road's real tilt (RANSAC's too): on 000750 it lies 0.066 m below
  // the nominal 1.73 m mount under the sensor, which the half-bin rule types as a shallow canyon.
  EXPECT_TRUE(r.terrain_class == TerrainClass::Floor ||
              (r.terrain_class == TerrainClass::Canyon && std::abs(r.step_height) < 0.1))
      << scan.name << ": " << toString(r.terrain_class) << ", step " << r.step_height;
  EXPECT_TRUE(r.passable);
  EXPECT_NEAR(r.plane.d, -1.73, 0.1);

  pcl::Indices inliers;
  classifier.planeInliers(r, 0.1, inliers);  // the tool's default --inlier-distance
  std::vector<char> drivable(cloud->size(), 0);
  for (const auto i : inliers) drivable[i] = 1;
  Scores s;
  std::size_t tp = 0, fp = 0, fn = 0;
  for (const auto i : *roi) {
    if (truth[i] == 0) continue;  // unlabelled: ignored, as SemanticKITTI does
    const bool g = isGround(truth[i]);
    tp += g && drivable[i];
    fp += !g && drivable[i];
    fn += g && !drivable[i];
  }
  s.precision = tp / double(tp + fp);
  s.recall = tp / double(tp + fn);
  s.f1 = 2 * s.precision * s.recall / (s.precision + s.recall);
  std::cout << "[ real data ] SemanticKITTI " << scan.name << ": precision " << s.precision
            << " recall " << s.recall << " F1 " << s.f1 << " (" << tp + fn
            << " ground points in the ROI)\n";
  RecordProperty("precision", std::to_string(s.precision));
  RecordProperty("recall", std::to_string(s.recall));
  RecordProperty("f1", std::to_string(s.f1));
  // The targets: what a user pointing the tool at a LiDAR log should get (docs/REAL_DATA.md).
  EXPECT_GT(s.precision, 0.9) << scan.name;
  EXPECT_GT(s.recall, 0.8) << scan.name;
}

INSTANTIATE_TEST_SUITE_P(SemanticKitti, RealScan, ::testing::ValuesIn(kScans),
                         [](const auto& info) { return std::string("scan_") + info.param.name; });

}  // namespace
