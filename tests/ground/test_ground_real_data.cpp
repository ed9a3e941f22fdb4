// HoughGroundSegmentation on the real scans of ../shared/data (read in place, never copied; every
// test skips when the folder is absent): SemanticKITTI under both scoring protocols, level and
// tilted by +-10 degrees with the attitude not given (docs/GROUND.md).
#include <pcl_terrain/common/cloud_io.h>
#include <pcl_terrain/ground/hough_ground_segmentation.h>

#include "support/ground_scoring.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cstdlib>
#include <filesystem>
#include <cstdio>
#include <iostream>
#include "support/test_files.h"

using namespace pcl_terrain;
using namespace pcl_terrain::test;

struct KittiScan {
  const char* name;
  float offset_x,
      offset_y;  // subtracted to put the sensor at the origin [m] (tests/apps/test_real_data.cpp)
  double min_f1_a, min_f1_b;  // measured less 0.003: a regression guard, not the target
};
// A stable name for ctest (the default prints the bytes, pointer included).
void PrintTo(const KittiScan& scan, std::ostream* os) {
  *os << scan.name;
}

namespace {
std::string sharedData() {
  return test::sharedDataPath("pointclouds");
}

const KittiScan kKitti[] = {{"000750", 0.f, 0.f, 0.984, 0.969},
                            {"000700", 1.5f, -99.75f, 0.979, 0.954}};

GroundSegmentationSettings kittiSettings() {
  GroundSegmentationSettings s;
  s.mount.height = 1.73;  // KITTI's Velodyne; the attitude is left to the segmentation
  s.zones.min_range = 2.7;
  s.zones.max_range = 80.0;
  return s;
}

bool loadKitti(const KittiScan& scan, pcl::PointCloud<pcl::PointXYZ>& cloud,
               std::vector<std::int32_t>& truth) {
  const std::string dir = sharedData() + "/semantickitti_open3dml_demo";
  std::string error;
  if (!io::loadCloud(dir + "/points/" + scan.name + ".npy", cloud, error)) return false;
  if (!io::loadNpyInt32(dir + "/labels/" + scan.name + ".npy", truth, error)) return false;
  for (auto& p : cloud) {
    p.x -= scan.offset_x;
    p.y -= scan.offset_y;
  }
  return truth.size() == cloud.size();
}

std::vector<std::uint8_t> segmentLabels(const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& cloud,
                                        const GroundSegmentationSettings& settings,
                                        GroundSegmentationResult& r) {
  HoughGroundSegmentation<pcl::PointXYZ> seg(settings);
  seg.setInputCloud(cloud);
  pcl::PointCloud<pcl::PointXYZL> labels;
  seg.segment(labels, r);
  std::vector<std::uint8_t> out(labels.size());
  for (std::size_t i = 0; i < labels.size(); ++i)
    out[i] = static_cast<std::uint8_t>(labels[i].label);
  return out;
}
}  // namespace

class GroundKitti : public ::testing::TestWithParam<KittiScan> {};

TEST_P(GroundKitti, BothProtocolsLevelAndTilted) {
  const KittiScan scan = GetParam();
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  std::vector<std::int32_t> truth;
  if (!loadKitti(scan, *cloud, truth))
    GTEST_SKIP() << "SemanticKITTI scans not present under " << sharedData();
  GroundSegmentationResult r;
  const auto level = segmentLabels(cloud, kittiSettings(), r);
  ASSERT_EQ(r.status, Status::Ok) << r.error;
  const GroundScore a = scoreKitti(truth, level, KittiProtocol::PaperA);
  const GroundScore b = scoreKitti(truth, level, KittiProtocol::StrictB);
  std::cout << "[ ground ] " << scan.name << " level: (a) " << a.text() << "  (b) " << b.text()
            << "  (" << r.time_ms << " ms, height " << r.sensor_height << " m)\n";
  // The targets are F1 0.99 under (a) and 0.97 under (b); measured (docs/GROUND.md): 000750
  // 0.987 / 0.972, 000700 0.982 / 0.957, so only (b) on 000750 is met. These bounds guard what is.
  EXPECT_GE(a.f1(), scan.min_f1_a) << scan.name;
  EXPECT_GE(b.f1(), scan.min_f1_b) << scan.name;
  // The same scan rotated about the sensor by +-10 deg about x and about y; the attitude is not
  // given.
  const struct {
    const char* axis;
    double deg;
  } tilts[] = {{"x", 10}, {"x", -10}, {"y", 10}, {"y", -10}};
  for (const auto& t : tilts) {
    const Eigen::Vector3f axis =
        t.axis[0] == 'x' ? Eigen::Vector3f::UnitX() : Eigen::Vector3f::UnitY();
    const Eigen::Matrix3f R =
        Eigen::AngleAxisf(static_cast<float>(t.deg * M_PI / 180.0), axis).toRotationMatrix();
    auto tilted = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>(*cloud);
    for (auto& p : *tilted) p.getVector3fMap() = R * p.getVector3fMap();
    GroundSegmentationResult rt;
    const auto labels = segmentLabels(tilted, kittiSettings(), rt);
    const GroundScore ta = scoreKitti(truth, labels, KittiProtocol::PaperA);
    const GroundScore tb = scoreKitti(truth, labels, KittiProtocol::StrictB);
    std::cout << "[ ground ] " << scan.name << " tilted " << t.deg << " deg about " << t.axis
              << ": (a) " << ta.text() << "  (b) " << tb.text() << "\n";
    EXPECT_GE(ta.f1(), a.f1() - 0.01) << scan.name << " tilted about " << t.axis << " by " << t.deg;
    EXPECT_GE(tb.f1(), b.f1() - 0.01) << scan.name << " tilted about " << t.axis << " by " << t.deg;
  }
}

INSTANTIATE_TEST_SUITE_P(SemanticKitti, GroundKitti, ::testing::ValuesIn(kKitti),
                         [](const auto& info) { return std::string("scan_") + info.param.name; });

namespace {
const char* const kIsprsSamples[] = {"11", "12", "21", "22", "23", "24", "31", "41",
                                     "42", "51", "52", "53", "54", "61", "71"};
}  // namespace

TEST(GroundIsprs, AirborneSamplesAreAcceptedAndSegmented) {
  // The 15 ISPRS filter-test samples (UTM, float32): every one of the 30 files loads (re-centred,
  // not refused as absurd), and the survey preset's errors stay at what docs/GROUND.md reports.
  const std::string dir = sharedData() + "/isprs_filtertest_pcd/samp";
  if (!std::filesystem::exists(dir + "11-utm.pcd"))
    GTEST_SKIP() << "ISPRS samples not present under " << sharedData();
  double total = 0.0;
  for (const char* s : kIsprsSamples) {
    auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    pcl::PointCloud<pcl::PointXYZ> ground;
    Eigen::Vector3d offset, ground_offset;
    std::string error;
    ASSERT_TRUE(io::loadCheckedCloud(dir + s + "-utm.pcd", *cloud, offset, error))
        << s << ": " << error;
    ASSERT_TRUE(io::loadCheckedCloud(dir + s + "-utm-ground.pcd", ground, ground_offset, error))
        << s << ": " << error;
    EXPECT_GT(offset.y(), 5e6) << "UTM northing re-centred";
    // The first N_ground points of a sample are its ground file (SOURCE.md).
    std::vector<std::uint8_t> truth(cloud->size(), 0);
    std::fill(truth.begin(), truth.begin() + static_cast<long>(ground.size()), 1);
    GroundSegmentationResult r;
    const auto labels = segmentLabels(cloud, GroundSegmentationSettings::preset("survey"), r);
    ASSERT_EQ(r.status, Status::Ok) << s << ": " << r.error;
    const IsprsErrors e = isprsErrors(truth, labels);
    std::printf(
        "[ ground ] ISPRS samp%s: type I %.2f %% type II %.2f %% total %.2f %% (%zu points, %.1f "
        "ms)\n",
        s, 100 * e.type1, 100 * e.type2, 100 * e.total, cloud->size(), r.time_ms);
    EXPECT_LT(e.total, 0.105) << "samp" << s;  // 9.9 % at most (samp11), docs/GROUND.md
    total += e.total;
  }
  const double mean = total / std::size(kIsprsSamples);
  std::printf("[ ground ] ISPRS mean total error %.2f %%\n", 100 * mean);
  EXPECT_LT(mean, 0.046)
      << "the survey preset's measured level (4.39 % with the morphological step (7), chosen on "
         "the chosen-on half; 6.4 % before it, 11.9 % before the height grid; PDAL's SMRF: 4.8 %, "
         "PCL's PMF: 8.3 %, docs/GROUND.md)";
}

TEST(GroundOuster, NoReturnsNeverVoteAndTheGroundIsFound) {
  // Two Ouster 128-beam scans, organised 1875 x 128, about 14 % of the pixels (0, 0, 0): no labels,
  // so what is checked is that the zeros are never ground and do not pull the ground plane to the
  // sensor.
  for (const char* name : {"000000", "000002"}) {
    const std::string path = sharedData() + "/ouster128_patchwork/" + name + ".pcd";
    if (!std::filesystem::exists(path))
      GTEST_SKIP() << "Ouster scans not present under " << sharedData();
    auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    Eigen::Vector3d offset;
    std::string error;
    ASSERT_TRUE(io::loadCheckedCloud(path, *cloud, offset, error)) << error;
    GroundSegmentationResult r;
    const auto labels = segmentLabels(cloud, GroundSegmentationSettings(), r);
    ASSERT_EQ(r.status, Status::Ok) << r.error;
    EXPECT_TRUE(r.seed_found);
    std::size_t zeros = 0, ground = 0;
    for (std::size_t i = 0; i < cloud->size(); ++i) {
      const auto& p = (*cloud)[i];
      const bool zero = p.x == 0.f && p.y == 0.f && p.z == 0.f;
      zeros += zero;
      ground += labels[i];
      if (zero) {
        ASSERT_EQ(labels[i], 0u) << name << " point " << i;
      }
    }
    EXPECT_GT(zeros, cloud->size() / 10) << "precondition: the no-returns";
    // The ground lies below the sensor, not at it (a plane through the zeros would give ~0 m).
    EXPECT_GT(r.sensor_height, 0.15) << name;
    EXPECT_GT(ground, (cloud->size() - zeros) / 7) << name;
    std::printf("[ ground ] Ouster %s: %zu of %zu returns ground, sensor %.2f m above it\n", name,
                ground, cloud->size() - zeros, r.sensor_height);
  }
}

TEST(GroundIndoor, RoomFloorAndTableTopAreGround) {
  // PCL's room scans (floor about 1.3 m below the scanner) and the stereo table scene (camera
  // frame: x right, y down, z forward; no floor in view, the table top is the lowest support).
  const std::string dir = sharedData() + "/pcl_indoor_scans/";
  if (!std::filesystem::exists(dir + "room_scan1.pcd"))
    GTEST_SKIP() << "indoor scans not present under " << sharedData();
  for (const char* name : {"room_scan1", "room_scan2"}) {
    auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    std::string error;
    ASSERT_TRUE(io::loadCloud(dir + name + ".pcd", *cloud, error)) << error;
    GroundSegmentationResult r;
    const auto labels = segmentLabels(cloud, GroundSegmentationSettings::preset("indoor"), r);
    ASSERT_EQ(r.status, Status::Ok) << r.error;
    EXPECT_NEAR(r.sensor_height, 1.3, 0.1) << name;
    // The floor's points lie within a few centimetres of z = -height; nothing else is ground.
    std::size_t ground = 0, off_floor = 0;
    for (std::size_t i = 0; i < cloud->size(); ++i) {
      if (!labels[i]) continue;
      ++ground;
      off_floor += std::abs((*cloud)[i].z + r.sensor_height) > 0.25;
    }
    EXPECT_GT(ground, cloud->size() / 20) << name;
    EXPECT_LT(off_floor, ground / 50) << name << ": ground points away from the floor";
  }
  auto table = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  std::string error;
  ASSERT_TRUE(io::loadCloud(dir + "table_scene_mug_stereo_textured.pcd", *table, error)) << error;
  GroundSegmentationSettings s = GroundSegmentationSettings::preset("indoor");
  Eigen::Matrix3d sensor_from_optical;
  sensor_from_optical << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  Eigen::Isometry3d t = s.mount.robotFromSensor();
  t.linear() = t.linear() * sensor_from_optical;
  s.mount = SensorMount::fromTransform(t);
  GroundSegmentationResult r;
  const auto labels = segmentLabels(table, s, r);
  ASSERT_EQ(r.status, Status::Ok) << r.error;
  std::size_t finite = 0, ground = 0;
  for (std::size_t i = 0; i < table->size(); ++i) {
    finite += std::isfinite((*table)[i].x);
    ground += labels[i];
  }
  // The table top fills most of the view; the mug, the wall and the shelf behind it do not.
  EXPECT_GT(ground, finite / 2);
  EXPECT_LT(ground, finite * 9 / 10);
  std::printf(
      "[ ground ] table scene: %zu of %zu points ground (the table top), camera %.2f m above it\n",
      ground, finite, r.sensor_height);
}
