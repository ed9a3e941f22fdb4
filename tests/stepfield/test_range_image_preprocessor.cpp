// RangeImagePreprocessor on the simulator's SR-3000 frames: a random stepfield with flying pixels
// at its edges (the simulator labels them), and a flat floor seen from a pitched and rolled mount.
#include <pcl_terrain/common/angles.h>
#include <pcl_terrain/common/range_image_preprocessor.h>
#include <pcl_terrain/sim/label.h>
#include <pcl_terrain/sim/scene_library.h>
#include <pcl_terrain/sim/sensor_model.h>
#include <pcl_terrain/sim/simulator.h>

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>
#include <string>

using namespace pcl_terrain;

namespace {

bool valid(const pcl::PointXYZ& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

// The SR-3000 0.75 m up, pitched down (and rolled) by the given angles [deg], with range noise
// sigma = noise_linear * range and every depth-edge pixel mixed when mixed is true.
struct Frame {
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  std::vector<int> mixed;  ///< pixels the simulator made flying pixels
  SensorMount mount;
};
Frame render(const std::string& scene, const std::map<std::string, std::string>& params,
             double pitch_deg, double roll_deg, double noise_linear, bool mixed,
             std::uint64_t seed) {
  sim::SensorModel sensor = sim::makeSensor("sr3000");
  sensor.noise_base = 0.0;
  sensor.noise_linear = noise_linear;
  sensor.mixed_pixel_probability = mixed ? 1.0 : 0.0;
  Frame f;
  f.mount.height = 0.75;
  f.mount.pitch = deg2rad(pitch_deg);
  f.mount.roll = deg2rad(roll_deg);
  const sim::Snapshot snap =
      sim::Simulator(sensor).render(sim::makeScene(scene, params, seed), f.mount, {}, seed);
  for (std::size_t i = 0; i < snap.sensor_cloud.size(); ++i) {
    const auto& p = snap.sensor_cloud[i];
    f.cloud->push_back(pcl::PointXYZ(p.x, p.y, p.z));
    if (p.label & sim::kMixedBit) f.mixed.push_back(static_cast<int>(i));
  }
  f.cloud->width = snap.sensor_cloud.width;  // push_back made it one row
  f.cloud->height = snap.sensor_cloud.height;
  f.cloud->is_dense = false;
  return f;
}

// A random stepfield from 0.3 m ahead, its grid turned by 21 deg.
Frame stepfieldFrame(bool mixed, std::uint64_t seed) {
  return render("stepfield", {{"grid_angle", "21"}, {"distance", "0.3"}}, 45.0, 0.0, 0.002, mixed,
                seed);
}

// A flat floor (no background).
Frame floorFrame(double pitch_deg, double roll_deg, double noise_linear, std::uint64_t seed) {
  return render("lab_floor", {{"background", "0"}}, pitch_deg, roll_deg, noise_linear, false, seed);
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
  const Frame frame = stepfieldFrame(true, 4);
  const auto& cloud = frame.cloud;
  const std::vector<int>& mixed = frame.mixed;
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
  const Frame frame = floorFrame(40.0, 3.0, 0.006, 5);  // flat floor 0.75 m below
  RangeImagePreprocessor<pcl::PointXYZ> pre;
  pre.setInputCloud(frame.cloud);
  pre.setSensorMount(frame.mount);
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

// Issue 26: the roll sign through this conversion, against rotations made by hand (not through
// SensorMount): a sensor 0.75 m up, 40 deg down, rolled 10 deg left side up (REP-103: about +x,
// y towards z) sees the level floor; levelled with roll +10 deg the floor is flat at z = 0, with
// -10 deg it is tilted by 20 deg.
TEST(RangeImagePreprocessor, LevelsARollOfTheLeftSideUpWithAPositiveRoll) {
  const double h = 0.75, pitch = deg2rad(40.0), roll = deg2rad(10.0);
  // robot <- sensor rotation: pitch about y (x towards -z: looking down), then roll about x.
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>(60, 40);
  for (int r = 0; r < 40; ++r)
    for (int c = 0; c < 60; ++c) {
      const Eigen::Vector3d floor(1.0 + 0.03 * r, 0.8 - 0.027 * c, 0.0);  // robot frame [m]
      const Eigen::Vector3d s = R.transpose() * (floor - Eigen::Vector3d(0.0, 0.0, h));
      (*cloud)(c, r) = pcl::PointXYZ(static_cast<float>(s.x()), static_cast<float>(s.y()),
                                     static_cast<float>(s.z()));
    }
  auto levelled = [&](double mount_roll) {
    SensorMount mount;
    mount.height = h;
    mount.pitch = pitch;
    mount.roll = mount_roll;
    RangeImagePreprocessor<pcl::PointXYZ> pre;
    pre.setInputCloud(cloud);
    pre.setSensorMount(mount);
    pre.setSmoothingKernel(1);
    pcl::PointCloud<pcl::PointXYZ> out;
    pre.filter(out);
    double lo = INFINITY, hi = -INFINITY;
    for (const auto& p : out)
      if (valid(p)) {
        lo = std::min(lo, static_cast<double>(p.z));
        hi = std::max(hi, static_cast<double>(p.z));
      }
    return std::make_pair(lo, hi);
  };
  const auto [lo, hi] = levelled(roll);
  EXPECT_NEAR(lo, 0.0, 1e-5);
  EXPECT_NEAR(hi, 0.0, 1e-5);
  const auto [flo, fhi] = levelled(-roll);
  EXPECT_GT(fhi - flo, 0.4) << "levelled with the opposite sign, the floor tilts by 20 deg";
}

TEST(RangeImagePreprocessor, MasksRegionAndRejectsUnorganised) {
  const auto cloud = floorFrame(45.0, 0.0, 0.005, 6).cloud;
  RangeImagePreprocessor<pcl::PointXYZ> pre;
  pre.addMaskRegion({40, 120, 96, 24});  // the robot's front at the bottom of the image
  pre.setInputCloud(cloud);
  pcl::PointCloud<pcl::PointXYZ> out;
  pre.filter(out);
  ASSERT_TRUE(out.isOrganized());
  for (int v = 120; v < 144; ++v)
    for (int u = 40; u < 136; ++u) EXPECT_FALSE(valid(out.at(u, v)));
  EXPECT_TRUE(valid(out.at(20, 130)));
  std::size_t finite_in_mask = 0;  // the simulator drops a few pixels; those were not masked
  for (int v = 120; v < 144; ++v)
    for (int u = 40; u < 136; ++u) finite_in_mask += valid(cloud->at(u, v));
  EXPECT_GT(finite_in_mask, 96u * 24u * 95 / 100);
  EXPECT_EQ(pre.getNumMasked(), finite_in_mask);

  auto flat = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  for (int i = 0; i < 10; ++i) flat->push_back({1.f, 0.f, float(i)});
  pre.setInputCloud(flat);
  pre.filter(out);
  EXPECT_TRUE(out.empty());
  EXPECT_THROW(pre.setSmoothingKernel(2), std::invalid_argument);
  EXPECT_THROW(pre.addMaskRegion({0, 0, -1, 1}), std::invalid_argument);
}
