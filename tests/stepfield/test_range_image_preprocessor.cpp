#include "stepfield_scene.h"

#include <pcl_terrain/common/range_image_preprocessor.h>

#include <gtest/gtest.h>

#include <cmath>
#include <set>

using namespace pcl_terrain;
using namespace pcl_terrain::stepfield_test;

namespace {

bool valid(const pcl::PointXYZ& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

Scene randomField(std::uint32_t seed) {
  return onePatchScene(GridPose{21 * kDeg, 0.02, 0.05, 0.09}, seed);
}

double zStd(const pcl::PointCloud<pcl::PointXYZ>& c, double mean) {
  double s = 0;
  int n = 0;
  for (const auto& p : c)
    if (valid(p)) {
      s += (p.z - mean) * (p.z - mean);
      ++n;
    }
  return std::sqrt(s / n);
}
}  // namespace

TEST(RangeImagePreprocessor, KeepsOrganisationAndRemovesMixedPixels) {
  SensorSetup ss;
  ss.noise_sigma = 0.002;
  ss.mixed_probability = 1.0;
  std::vector<int> mixed;
  auto cloud = renderSensorView(randomField(3), ss, 4, &mixed).makeShared();
  ASSERT_GT(mixed.size(), 100u);
  RangeImagePreprocessor<pcl::PointXYZ> pre;
  pre.setInputCloud(cloud);
  pre.setSmoothingKernel(1);
  pcl::PointCloud<pcl::PointXYZ> out;
  pre.filter(out);
  EXPECT_EQ(out.width, 176u);
  EXPECT_EQ(out.height, 144u);
  EXPECT_TRUE(out.isOrganized());
  std::size_t removed_mixed = 0;
  for (int i : mixed) removed_mixed += !valid(out[i]);
  const std::set<int> mixed_set(mixed.begin(), mixed.end());
  std::size_t clean = 0, removed_clean = 0;
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (mixed_set.count(static_cast<int>(i)) || !valid((*cloud)[i])) continue;
    ++clean;
    removed_clean += !valid(out[i]);
  }
  EXPECT_GE(removed_mixed, mixed.size() * 80 / 100) << removed_mixed << " of " << mixed.size();
  EXPECT_LE(removed_clean, clean * 3 / 100) << removed_clean << " of " << clean;
  EXPECT_EQ(pre.getNumMixedRemoved(), removed_mixed + removed_clean);
}

TEST(RangeImagePreprocessor, PutsTheFloorAtZeroByTheMountAndSmooths) {
  SensorSetup ss;
  ss.pitch_deg = 40;
  ss.roll_deg = 3;
  ss.noise_sigma = 0.006;
  ss.mixed_probability = 0.0;
  auto cloud = renderSensorView(Scene(), ss, 5).makeShared();  // flat floor 0.75 m below
  RangeImagePreprocessor<pcl::PointXYZ> pre;
  pre.setInputCloud(cloud);
  SensorMount mount;
  mount.height = ss.sensor_height;
  mount.pitch = 40 * kDeg;
  mount.roll = 3 * kDeg;
  pre.setSensorMount(mount);
  pre.setSmoothingKernel(1);
  pcl::PointCloud<pcl::PointXYZ> raw, smooth;
  pre.filter(raw);
  pre.setSmoothingKernel(3);
  pre.filter(smooth);
  double sum = 0;
  int n = 0;
  for (const auto& p : raw)
    if (valid(p)) {
      sum += p.z;
      ++n;
    }
  ASSERT_GT(n, 20000);
  EXPECT_NEAR(sum / n, 0.0, 0.005);  // robot frame: the floor is horizontal at z = 0
  const double raw_std = zStd(raw, 0.0), smooth_std = zStd(smooth, 0.0);
  EXPECT_LT(raw_std, 0.02);
  EXPECT_LT(smooth_std, 0.6 * raw_std) << raw_std << " -> " << smooth_std;
}

TEST(RangeImagePreprocessor, MasksRegionAndRejectsUnorganised) {
  SensorSetup ss;
  ss.mixed_probability = 0.0;
  auto cloud = renderSensorView(Scene(), ss, 6).makeShared();
  RangeImagePreprocessor<pcl::PointXYZ> pre;
  pre.addMaskRegion({40, 120, 96, 24});  // the robot's front at the bottom of the image
  pre.setInputCloud(cloud);
  pcl::PointCloud<pcl::PointXYZ> out;
  pre.filter(out);
  ASSERT_TRUE(out.isOrganized());
  for (int v = 120; v < 144; ++v)
    for (int u = 40; u < 136; ++u) EXPECT_FALSE(valid(out.at(u, v)));
  EXPECT_TRUE(valid(out.at(20, 130)));
  EXPECT_EQ(pre.getNumMasked(), 96u * 24u);

  auto flat = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  for (int i = 0; i < 10; ++i) flat->push_back({1.f, 0.f, float(i)});
  pre.setInputCloud(flat);
  pre.filter(out);
  EXPECT_TRUE(out.empty());
  EXPECT_THROW(pre.setSmoothingKernel(2), std::invalid_argument);
  EXPECT_THROW(pre.addMaskRegion({0, 0, -1, 1}), std::invalid_argument);
}
