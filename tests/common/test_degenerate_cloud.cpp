// The one rule for clouds without terrain (issue 30), and the sweep-file bound that keeps 3 GB of
// zeros from becoming 187 M points.
#include "io_test_utils.h"

#include <pcl_terrain/common/degenerate_cloud.h>

#include <cmath>
#include <filesystem>

namespace pcl_terrain_test {
namespace {

using pcl_terrain::DegenerateCloudCheck;
using ::testing::HasSubstr;

std::string reasonOf(const std::vector<pcl::PointXYZ>& points) {
  DegenerateCloudCheck check;
  for (const auto& p : points) check.add(p.x, p.y, p.z);
  return check.reason();
}

TEST(DegenerateCloud, NamesEachKind) {
  const float nan = std::nanf("");
  EXPECT_EQ(reasonOf({}), "no points");
  EXPECT_EQ(reasonOf({{nan, nan, nan}, {INFINITY, 0, 0}}),
            "no finite point (all 2 are no-returns)");
  EXPECT_EQ(reasonOf(std::vector<pcl::PointXYZ>(7, pcl::PointXYZ(0, 0, 0))),
            "all 7 finite points are at the origin (no-returns)");
  std::vector<pcl::PointXYZ> repeated(9, pcl::PointXYZ(1.5f, 0.25f, -0.5f));
  repeated.push_back({nan, nan, nan});
  EXPECT_EQ(reasonOf(repeated), "all 9 finite points are the same point (1.5, 0.25, -0.5)");
  EXPECT_EQ(reasonOf({{1, 2, 3}, {nan, 0, 0}}), "one finite point only (1, 2, 3)");
}

TEST(DegenerateCloud, TwoDistinctPointsAreEnough) {
  // The rule says only "degenerate"; too few points is each method's own requirement.
  std::vector<pcl::PointXYZ> points(1000, pcl::PointXYZ(0, 0, 0));
  points.push_back(pcl::PointXYZ(0, 0, 1e-6f));
  EXPECT_EQ(reasonOf(points), "");
  DegenerateCloudCheck check;
  check.add(1, 1, 1);
  EXPECT_FALSE(check.distinct());
  check.add(1, 1, 1.0001f);
  EXPECT_TRUE(check.distinct());
}

class SweepFiles : public CloudLoadTest {};

TEST_F(SweepFiles, MoreRecordsThanOneSweepAreRefusedBeforeReading) {
  // A hole of 3 GB: no disk used, and refused by its size alone (nothing is allocated or read).
  const std::string zeros = write("zeros.bin", "");
  std::filesystem::resize_file(zeros, 3000000000ull);
  EXPECT_EQ(failure(zeros),
            "file of 187500000 records (KITTI .bin: one sensor sweep) is more than the limit of "
            "10000000 points");
  std::filesystem::resize_file(zeros, 16 * (pcl_terrain::io::kMaxSweepPoints + 1));
  EXPECT_THAT(failure(zeros), HasSubstr("more than the limit of 10000000"));
  // At the limit it is read (all at the origin: the tools then say insufficient data).
  std::filesystem::resize_file(zeros, 16 * 1000);
  EXPECT_EQ(success(zeros).size(), 1000u);
}

}  // namespace
}  // namespace pcl_terrain_test
