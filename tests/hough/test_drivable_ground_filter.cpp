#include <pcl_terrain/hough/drivable_ground_filter.h>

#include "classifier_fixtures.h"
#include "support/filter_indices_contract.h"

#include <pcl/filters/passthrough.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <set>

using namespace pcl_terrain;
using namespace pcl_terrain::test;
namespace syn = pcl_terrain::synthetic;

namespace {
// A floor with one 0.4 m box standing on it 1.5 m ahead, seen by the ToF sensor, in the levelled
// robot frame.
pcl::PointCloud<pcl::PointXYZ>::Ptr floorWithBoxCloud() {
  const syn::HeightField floor_with_box = [](float x, float y) {
    return (x > 1.5f && x < 2.0f && y > -0.3f && y < 0.3f) ? -0.1f : -0.5f;
  };
  return syn::renderHeightField(floor_with_box, tofSensor(), kSeed, /*sensor_frame=*/false)
      .makeShared();
}

HoughClassifierSettings levelParams() {
  HoughClassifierSettings p;
  p.mount.height = 0.5;
  return p;
}

// floorWithBoxCloud() with every 29th pixel a no-return (NaN) on top of the sensor's own.
pcl::PointCloud<pcl::PointXYZ>::Ptr floorWithBoxAndHoles() {
  auto cloud = floorWithBoxCloud();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (std::size_t i = 0; i < cloud->size(); i += 29)
    (*cloud)[i].x = (*cloud)[i].y = (*cloud)[i].z = nan;
  cloud->is_dense = false;
  return cloud;
}

pcl::Indices everyOther(std::size_t n) {
  pcl::Indices subset;
  for (std::size_t i = 0; i < n; i += 2) subset.push_back(static_cast<pcl::index_t>(i));
  return subset;
}
}  // namespace

// PCL's FilterIndices contract (support/filter_indices_contract.h) on PCL's PassThrough, the
// oracle, and on DrivableGroundFilter, on the same frame: negative mode, removed indices, an index
// subset, filter(cloud) and keep-organised with a user filter value (issue 26).
TEST(FilterIndicesContract, PclPassThroughIsTheOracle) {
  const auto cloud = floorWithBoxAndHoles();
  pcl::PassThrough<pcl::PointXYZ> floor_band(/*extract_removed_indices=*/true);
  floor_band.setInputCloud(cloud);
  floor_band.setFilterFieldName("z");
  floor_band.setFilterLimits(-0.6f, -0.4f);  // the floor, not the box top
  expectFilterIndicesContract(floor_band, *cloud, everyOther(cloud->size()), "pcl::PassThrough");
}

TEST(FilterIndicesContract, DrivableGroundFilterKeepsIt) {
  const auto cloud = floorWithBoxAndHoles();
  DrivableGroundFilter<pcl::PointXYZ> ground(/*extract_removed_indices=*/true);
  ground.setClassifierParameters(levelParams());
  ground.setDistanceThreshold(0.1);
  ground.setInputCloud(cloud);
  expectFilterIndicesContract(ground, *cloud, everyOther(cloud->size()), "DrivableGroundFilter");
  EXPECT_EQ(ground.getClassification().terrain_class, TerrainClass::Floor);
}

TEST(DrivableGroundFilter, KeepsTheFloorPointsAndNothingElse) {
  const auto cloud = floorWithBoxCloud();
  DrivableGroundFilter<pcl::PointXYZ> filter(/*extract_removed_indices=*/true);
  filter.setClassifierParameters(levelParams());
  filter.setDistanceThreshold(0.1);
  filter.setInputCloud(cloud);
  pcl::Indices kept;
  filter.filter(kept);
  ASSERT_EQ(filter.getClassification().terrain_class, TerrainClass::Floor);

  // Oracle: the finite points within 0.1 m of z = -0.5.
  pcl::Indices expected;
  for (int i = 0; i < static_cast<int>(cloud->size()); ++i) {
    const auto& p = (*cloud)[i];
    if (std::isfinite(p.z) && std::abs(p.z + 0.5f) <= 0.1f) expected.push_back(i);
  }
  // The refined plane is within a millimetre of the truth, so at most a handful of noisy
  // points at the band's edge may differ.
  std::vector<int> diff;
  std::set_symmetric_difference(kept.begin(), kept.end(), expected.begin(), expected.end(),
                                std::back_inserter(diff));
  EXPECT_LT(diff.size(), expected.size() / 200) << "seed " << kSeed;
  for (int i : kept) EXPECT_LT((*cloud)[i].z, -0.3f);  // no box-top point

  // Removed = every other index, including the NaN pixels.
  const auto removed = filter.getRemovedIndices();
  EXPECT_EQ(kept.size() + removed->size(), cloud->size());
}

TEST(DrivableGroundFilter, NegativeGivesTheFiniteComplement) {
  const auto cloud = floorWithBoxCloud();
  DrivableGroundFilter<pcl::PointXYZ> filter;
  filter.setClassifierParameters(levelParams());
  filter.setInputCloud(cloud);
  pcl::Indices kept, rest;
  filter.filter(kept);
  filter.setNegative(true);
  filter.filter(rest);
  // The no-return pixels are in neither: PCL's PassThrough removes them in both modes.
  std::size_t finite = 0;
  for (const auto& p : *cloud)
    finite += std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
  ASSERT_LT(finite, cloud->size()) << "the frame needs no-return pixels";
  EXPECT_EQ(kept.size() + rest.size(), finite);
  for (const auto i : rest) EXPECT_TRUE(std::isfinite((*cloud)[i].z)) << i;
  std::vector<int> both;
  std::set_intersection(kept.begin(), kept.end(), rest.begin(), rest.end(),
                        std::back_inserter(both));
  EXPECT_TRUE(both.empty());
}

TEST(DrivableGroundFilter, KeepsNothingInFrontOfAWall) {
  const syn::SensorSpec s = tofSensor();
  auto cloud = syn::renderHeightField(syn::wallScene(0.5f, 0.8f), s, kSeed, true).makeShared();
  DrivableGroundFilter<pcl::PointXYZ> filter;
  filter.setClassifierParameters(paramsFor(0.5f, 9.0));
  filter.setInputCloud(cloud);
  pcl::Indices kept;
  filter.filter(kept);
  EXPECT_EQ(filter.getClassification().terrain_class, TerrainClass::Obstacle);
  EXPECT_TRUE(kept.empty());
}

TEST(DrivableGroundFilter, KeepOrganizedReplacesRemovedPointsWithNaN) {
  const auto cloud = floorWithBoxCloud();
  DrivableGroundFilter<pcl::PointXYZ> filter;
  filter.setClassifierParameters(levelParams());
  filter.setKeepOrganized(true);
  filter.setInputCloud(cloud);
  pcl::PointCloud<pcl::PointXYZ> out;
  filter.filter(out);
  EXPECT_EQ(out.width, cloud->width);
  EXPECT_EQ(out.height, cloud->height);
  std::size_t finite = 0;
  for (const auto& p : out) {
    if (!std::isfinite(p.z)) continue;
    ++finite;
    EXPECT_NEAR(p.z, -0.5f, 0.1f + 0.002f);  // band + refined-plane error
  }
  EXPECT_GT(finite, cloud->size() / 2);
  EXPECT_THROW(filter.setDistanceThreshold(-1.0), std::invalid_argument);
}
