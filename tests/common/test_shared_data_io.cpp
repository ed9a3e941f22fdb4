/// \file test_shared_data_io.cpp
/// \brief The loaders on the real third-party files in ../shared/data (skipped when absent).

#include "io_test_utils.h"

#include <pcl_terrain/common/cloud_io.h>

#include <cstdlib>
#include <filesystem>
#include "support/test_files.h"

namespace {

/// The shared data folder next to the source tree, or empty if it is not there.
std::string sharedData() {
  const std::string dir = pcl_terrain::test::sharedDataPath("pointclouds");
  return std::filesystem::is_directory(dir) ? dir : std::string();
}

#define REQUIRE_SHARED_DATA(dir)        \
  const std::string dir = sharedData(); \
  if (dir.empty()) GTEST_SKIP() << "../shared/data not present (or PCL_TERRAIN_SOURCE_DIR unset)"

/// Loads \a file, expecting success and (for robot-frame data) no coordinate beyond 1e6 m.
pcl::PointCloud<pcl::PointXYZ> mustLoad(const std::string& file, bool robot_frame = true) {
  pcl::PointCloud<pcl::PointXYZ> cloud;
  std::string error;
  EXPECT_TRUE(pcl_terrain::io::loadCloud(file, cloud, error)) << file << ": " << error;
  std::string reason;
  EXPECT_EQ(pcl_terrain::io::hasAbsurdCoordinates(cloud, 1e6, reason), !robot_frame)
      << file << ": " << reason;
  return cloud;
}

TEST(SharedData, SemanticKittiScansAndLabels) {
  REQUIRE_SHARED_DATA(dir);
  for (const auto& [scan, n] :
       {std::pair<const char*, std::size_t>{"000700", 85962}, {"000750", 86139}}) {
    SCOPED_TRACE(scan);
    const auto cloud = mustLoad(dir + "/semantickitti_open3dml_demo/points/" + scan + ".npy");
    EXPECT_EQ(cloud.size(), n);
    EXPECT_EQ(cloud.height, 1u);
    std::vector<std::int32_t> labels;
    std::string error;
    ASSERT_TRUE(pcl_terrain::io::loadNpyInt32(
        dir + "/semantickitti_open3dml_demo/labels/" + scan + ".npy", labels, error))
        << error;
    EXPECT_EQ(labels.size(), n);
    // Learning-map ids are 0-19 (SOURCE.md).
    EXPECT_GE(*std::min_element(labels.begin(), labels.end()), 0);
    EXPECT_LE(*std::max_element(labels.begin(), labels.end()), 19);
  }
}

TEST(SharedData, KittiAndNuscenesBin) {
  REQUIRE_SHARED_DATA(dir);
  // 275808 bytes / 16 and 693760 bytes / 20.
  EXPECT_EQ(mustLoad(dir + "/mmdet3d_demo_clouds/kitti_000008.bin").size(), 17238u);
  EXPECT_EQ(
      mustLoad(dir + "/mmdet3d_demo_clouds/"
                     "nuscenes_n015-2018-07-24-11-22-45+0800__LIDAR_TOP__1532402927647951.pcd.bin")
          .size(),
      34688u);
}

TEST(SharedData, OusterOrganisedPcdWithExtraFields) {
  REQUIRE_SHARED_DATA(dir);
  for (const char* f : {"000000.pcd", "000002.pcd"}) {
    SCOPED_TRACE(f);
    std::string error;
    EXPECT_TRUE(pcl_terrain::io::checkPcdHeader(dir + "/ouster128_patchwork/" + f, error)) << error;
    const auto cloud = mustLoad(dir + "/ouster128_patchwork/" + f);
    EXPECT_EQ(cloud.width, 1875u);
    EXPECT_EQ(cloud.height, 128u);
    EXPECT_EQ(cloud.size(), 240000u);
    // About 14 % no-returns stored as (0, 0, 0) (data README).
    std::size_t zeros = 0;
    for (const auto& p : cloud) zeros += (p.x == 0 && p.y == 0 && p.z == 0);
    EXPECT_GT(zeros, cloud.size() / 20);
    EXPECT_LT(zeros, cloud.size() / 4);
  }
}

TEST(SharedData, PclIndoorScans) {
  REQUIRE_SHARED_DATA(dir);
  EXPECT_EQ(mustLoad(dir + "/pcl_indoor_scans/room_scan1.pcd").size(), 112586u);
  const auto mug = mustLoad(dir + "/pcl_indoor_scans/table_scene_mug_stereo_textured.pcd");
  EXPECT_EQ(mug.width, 640u);
  EXPECT_EQ(mug.height, 480u);
  // Airborne UTM: northing ~5.4e6 m, so a 1e6 m "absurd" limit flags it; callers must
  // re-centre such data or raise the limit.
  EXPECT_EQ(mustLoad(dir + "/isprs_filtertest_pcd/samp11-utm.pcd", false).size(), 38010u);
}

}  // namespace
