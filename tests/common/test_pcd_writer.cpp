/// \file test_pcd_writer.cpp
/// \brief Our PCD writer (pcd_writer.h) against PCL's own: the same header, the same binary file,
///        and binary_compressed files that pcl::io::loadPCDFile and loadCloud read back exactly.

#include "io_test_utils.h"
#include "support/test_files.h"

#include <pcl_terrain/common/pcd_writer.h>

#include <pcl/common/io.h>
#include <pcl/io/pcd_io.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <cstdlib>
#include <iterator>
#include <random>

namespace {

using pcl_terrain::io::PcdData;
using pcl_terrain::io::savePcdAtomically;
using pcl_terrain::test::readBytes;
using ::testing::HasSubstr;

using PcdWriter = pcl_terrain_test::TempDirTest;

/// \brief n labelled points from a fixed seed, with a NaN point at index 3 when n > 3.
pcl::PointCloud<pcl::PointXYZL> labelledCloud(std::size_t n, unsigned seed = 7) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> coordinate(-20.0f, 20.0f);
  pcl::PointCloud<pcl::PointXYZL> cloud;
  for (std::size_t i = 0; i < n; ++i) {
    pcl::PointXYZL p;
    p.x = coordinate(rng);
    p.y = coordinate(rng);
    p.z = coordinate(rng);
    p.label = static_cast<std::uint32_t>(rng() % 5);
    cloud.push_back(p);
  }
  if (n > 3) cloud[3].x = cloud[3].y = cloud[3].z = std::numeric_limits<float>::quiet_NaN();
  cloud.is_dense = false;
  return cloud;
}

/// \brief Bitwise equality of two points' fields (NaN == NaN).
template <typename PointT>
void expectSameBits(const pcl::PointCloud<PointT>& a, const pcl::PointCloud<PointT>& b) {
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(a.width, b.width);
  EXPECT_EQ(a.height, b.height);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(std::memcmp(&a[i].x, &b[i].x, 3 * sizeof(float)), 0) << "point " << i;
  }
}

TEST_F(PcdWriter, HeaderIsPclsForEveryPointTypeAndViewpoint) {
  pcl::PointCloud<pcl::PointXYZRGB> rgb(5, 2);  // organised; rgb is declared U, as PCL does
  rgb.sensor_origin_ = Eigen::Vector4f(1.5f, -2.25f, 0.125f, 0.0f);
  rgb.sensor_orientation_ = Eigen::Quaternionf(0.5f, 0.5f, -0.5f, 0.5f);
  pcl::PCLPointCloud2 blob;
  pcl::toPCLPointCloud2(rgb, blob);
  EXPECT_EQ(pcl_terrain::io::pcdHeader(blob.fields, rgb.width, rgb.height, rgb.sensor_origin_,
                                       rgb.sensor_orientation_, PcdData::Binary),
            pcl::PCDWriter().generateHeader(rgb) + "DATA binary\n");
  const pcl::PointCloud<pcl::PointXYZL> labels = labelledCloud(4);
  pcl::toPCLPointCloud2(labels, blob);
  EXPECT_EQ(
      pcl_terrain::io::pcdHeader(blob.fields, labels.width, labels.height, labels.sensor_origin_,
                                 labels.sensor_orientation_, PcdData::BinaryCompressed),
      pcl::PCDWriter().generateHeader(labels) + "DATA binary_compressed\n");
}

TEST_F(PcdWriter, BinaryFileIsByteForBytePclsTemplatedWriter) {
  const pcl::PointCloud<pcl::PointXYZL> cloud = labelledCloud(1000);
  std::string error;
  ASSERT_TRUE(savePcdAtomically(path("ours.pcd"), cloud, PcdData::Binary, error)) << error;
  ASSERT_EQ(pcl::PCDWriter().writeBinary(path("pcl.pcd"), cloud), 0);
  const std::string ours = readBytes(path("ours.pcd"));
  EXPECT_EQ(ours.size(), readBytes(path("pcl.pcd")).size());
  EXPECT_TRUE(ours == readBytes(path("pcl.pcd")));
  // PointXYZ's struct has 4 bytes of padding: the file holds 12 bytes per point, not 16.
  pcl::PointCloud<pcl::PointXYZ> xyz;
  pcl::copyPointCloud(cloud, xyz);
  ASSERT_TRUE(savePcdAtomically(path("xyz.pcd"), xyz, PcdData::Binary, error)) << error;
  ASSERT_EQ(pcl::PCDWriter().writeBinary(path("xyz_pcl.pcd"), xyz), 0);
  EXPECT_TRUE(readBytes(path("xyz.pcd")) == readBytes(path("xyz_pcl.pcd")));
}

TEST_F(PcdWriter, CompressedFileReadsBackExactlyThroughPclAndOurReader) {
  // Random values (incompressible: literal runs), one long repeated value (overlapping matches
  // longer than one LZF back-reference holds), a NaN and an organised shape.
  pcl::PointCloud<pcl::PointXYZL> cloud = labelledCloud(4000, 11);
  for (std::size_t i = 1000; i < 3000; ++i) cloud[i] = cloud[999];
  cloud.width = 80;
  cloud.height = 50;
  std::string error;
  ASSERT_TRUE(savePcdAtomically(path("c.pcd"), cloud, PcdData::BinaryCompressed, error)) << error;
  pcl::PointCloud<pcl::PointXYZL> by_pcl;
  ASSERT_EQ(pcl::io::loadPCDFile(path("c.pcd"), by_pcl), 0);
  expectSameBits(cloud, by_pcl);
  for (std::size_t i = 0; i < cloud.size(); ++i) EXPECT_EQ(by_pcl[i].label, cloud[i].label) << i;
  pcl::PointCloud<pcl::PointXYZ> by_us;
  ASSERT_TRUE(pcl_terrain::io::loadCloud(path("c.pcd"), by_us, error)) << error;
  pcl::PointCloud<pcl::PointXYZ> expected;
  pcl::copyPointCloud(cloud, expected);
  expectSameBits(expected, by_us);
  // Half the points repeat one point: the file is well under the 16 bytes per point of binary.
  EXPECT_LT(readBytes(path("c.pcd")).size(), cloud.size() * 16 * 3 / 5);
}

TEST_F(PcdWriter, EmptyCloudsWriteAndReadBackInBothEncodings) {
  const pcl::PointCloud<pcl::PointXYZL> empty;
  for (const PcdData data : {PcdData::Binary, PcdData::BinaryCompressed}) {
    std::string error;
    ASSERT_TRUE(savePcdAtomically(path("e.pcd"), empty, data, error)) << error;
    pcl::PointCloud<pcl::PointXYZ> back;
    back.push_back(pcl::PointXYZ(1, 2, 3));
    EXPECT_TRUE(pcl_terrain::io::loadCloud(path("e.pcd"), back, error)) << error;
    EXPECT_TRUE(back.empty());
  }
}

TEST_F(PcdWriter, FieldOutsideThePointIsRefusedAndNothingIsWritten) {
  pcl::PCLPointCloud2 blob;
  pcl::toPCLPointCloud2(labelledCloud(3), blob);
  blob.fields.back().offset = blob.point_step;  // "label" past the end of each point
  std::string error;
  EXPECT_FALSE(savePcdAtomically(path("bad.pcd"), blob, Eigen::Vector4f::Zero(),
                                 Eigen::Quaternionf::Identity(), PcdData::Binary, error));
  EXPECT_THAT(error, HasSubstr("bad.pcd"));
  EXPECT_THAT(error, HasSubstr("field 'label' does not fit in a point of 32 bytes"));
  EXPECT_FALSE(std::filesystem::exists(path("bad.pcd")));
}

TEST_F(PcdWriter, ShortDataIsRefused) {
  pcl::PCLPointCloud2 blob;
  pcl::toPCLPointCloud2(labelledCloud(3), blob);
  blob.data.resize(blob.data.size() - 1);
  std::string error;
  std::string bytes;
  EXPECT_FALSE(pcl_terrain::io::pcdBytes(blob, Eigen::Vector4f::Zero(),
                                         Eigen::Quaternionf::Identity(), PcdData::Binary, bytes,
                                         error));
  EXPECT_EQ(error, "the cloud holds 95 bytes for 3 points of 32");
}

// A full disk (issue 30): a 64 KiB tmpfs mounted for the test, where a 25,000-point cloud does not
// fit. The reason is the OS's, the destination keeps its old content and no temporary is left.
// Needs root and a kernel that lets it mount (skipped otherwise).
TEST_F(PcdWriter, FullDiskSaysNoSpaceAndLeavesTheOldFile) {
  const std::string mount_point = path("small");
  std::filesystem::create_directories(mount_point);
  const std::string mount = "mount -t tmpfs -o size=64k tmpfs '" + mount_point + "' 2>/dev/null";
  if (std::system(mount.c_str()) != 0) GTEST_SKIP() << "cannot mount a tmpfs here";
  const std::string target = mount_point + "/cloud.pcd";
  std::string error;
  ASSERT_TRUE(savePcdAtomically(target, labelledCloud(10), PcdData::Binary, error)) << error;
  const std::string old_bytes = readBytes(target);
  const bool saved = savePcdAtomically(target, labelledCloud(25000), PcdData::Binary, error);
  const std::size_t entries = static_cast<std::size_t>(std::distance(
      std::filesystem::directory_iterator(mount_point), std::filesystem::directory_iterator()));
  const std::string kept = readBytes(target);
  std::system(("umount '" + mount_point + "'").c_str());
  EXPECT_FALSE(saved);
  EXPECT_EQ(error, "writing failed: No space left on device");
  EXPECT_EQ(entries, 1u) << "a temporary was left behind";
  EXPECT_TRUE(kept == old_bytes);
}

}  // namespace
