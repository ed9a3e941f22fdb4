// Geometry of the sensor models: organised size, frames, range limits, known distances.
#include "sim_test_util.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace pcl_terrain::sim {
namespace {

using test::cleanSensor;
using test::mount;
using test::render;

TEST(SimSensor, OrganisedSizeOfEachSensor) {
  const std::map<std::string, std::pair<int, int>> sizes = {{"sr3000", {176, 144}},
                                                            {"stereo_stoc", {640, 480}},
                                                            {"lidar64", {1800, 64}},
                                                            {"usarsim_tof", {48, 40}}};
  for (const auto& [name, wh] : sizes) {
    const Snapshot s = render("lab_floor", {}, makeSensor(name), mount(0.45, 15), 1);
    EXPECT_EQ(s.robot_cloud.width, static_cast<std::uint32_t>(wh.first)) << name;
    EXPECT_EQ(s.robot_cloud.height, static_cast<std::uint32_t>(wh.second)) << name;
    EXPECT_EQ(s.sensor_cloud.size(), s.robot_cloud.size()) << name;
    EXPECT_FALSE(s.robot_cloud.is_dense) << name;
  }
}

TEST(SimSensor, FloorIsZeroInRobotFrameWhateverTheMount) {
  for (double h : {0.3, 0.45, 0.8}) {
    for (double pitch : {0.0, 15.0, 30.0}) {
      const Snapshot s =
          render("lab_floor", {{"background", "0"}}, cleanSensor("sr3000"), mount(h, pitch), 3);
      std::size_t n = 0;
      for (const auto& p : s.robot_cloud) {
        if (!std::isfinite(p.z)) continue;
        ++n;
        ASSERT_NEAR(p.z, 0.0, 1e-3) << "h=" << h << " pitch=" << pitch << " seed 3";
      }
      EXPECT_GT(n, 1000u) << "h=" << h << " pitch=" << pitch;
    }
  }
}

TEST(SimSensor, NoisyFloorStaysWithinNoise) {
  // SR-3000 sigma = 4 mm + 6 mm/m: the mean is unbiased, the spread a few centimetres.
  const Snapshot s =
      render("lab_floor", {{"background", "0"}}, makeSensor("sr3000"), mount(0.45, 15), 11);
  double sum = 0, sq = 0;
  std::size_t n = 0;
  for (const auto& p : s.robot_cloud) {
    if (!std::isfinite(p.z) || labelMixed(p.label)) continue;
    sum += p.z;
    sq += p.z * p.z;
    ++n;
  }
  ASSERT_GT(n, 5000u);
  const double mean = sum / n, sd = std::sqrt(sq / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 0.01) << "seed 11";
  EXPECT_LT(sd, 0.05);
  EXPECT_GT(sd, 0.002);  // there is noise at all
}

TEST(SimSensor, RangesWithinLimitsAndNaNBeyond) {
  // Level sensor over a floor: rays at or above the horizon never reach ground within 7.5 m.
  const SensorModel sensor = cleanSensor("sr3000");
  const Snapshot s = render("lab_floor", {{"background", "0"}}, sensor, mount(0.45, 0), 5);
  std::size_t nan_upper = 0, upper = 0;
  for (std::uint32_t v = 0; v < s.sensor_cloud.height; ++v)
    for (std::uint32_t u = 0; u < s.sensor_cloud.width; ++u) {
      const auto& p = s.sensor_cloud.at(u, v);
      if (v < s.sensor_cloud.height / 2) {
        ++upper;
        nan_upper += std::isfinite(p.x) ? 0 : 1;
      }
      if (!std::isfinite(p.x)) {
        EXPECT_EQ(p.label, 0u);
        continue;
      }
      const double r = std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z);
      EXPECT_GE(r, sensor.min_range - 1e-4);
      EXPECT_LE(r, sensor.max_range + 1e-4);
    }
  EXPECT_EQ(nan_upper, upper);  // the whole upper half is sky: no return
}

TEST(SimSensor, WallAtKnownDistance) {
  for (double d : {1.0, 2.5}) {
    const Snapshot s =
        render("wall", {{"distance", std::to_string(d)}}, cleanSensor("sr3000"), mount(0.45, 0), 2);
    const auto& centre = s.robot_cloud.at(88, 72);
    EXPECT_NEAR(centre.x, d, 1e-3);
    EXPECT_EQ(labelKind(centre.label), SurfaceKind::Wall);
    std::size_t wall = 0;
    for (const auto& p : s.robot_cloud)
      if (std::isfinite(p.x) && labelKind(p.label) == SurfaceKind::Wall) {
        ++wall;
        ASSERT_NEAR(p.x, d, 1e-3);
      }
    EXPECT_GT(wall, 5000u);
  }
}

TEST(SimSensor, StereoMeasuresDepthWithQuadraticNoise) {
  SensorModel s = makeSensor("stereo_stoc");
  s.needs_texture = false;
  s.dropout = 0;
  auto spread = [&](double d) {
    const Snapshot snap = render("wall", {{"distance", std::to_string(d)}}, s, mount(0.45, 0), 9);
    double sum = 0, sq = 0;
    std::size_t n = 0;
    for (const auto& p : snap.robot_cloud)
      if (std::isfinite(p.x) && labelKind(p.label) == SurfaceKind::Wall) {
        sum += p.x;
        sq += p.x * p.x;
        ++n;
      }
    const double m = sum / n;
    EXPECT_NEAR(m, d, 0.01) << "depth mean at " << d;
    return std::sqrt(sq / n - m * m);
  };
  const double s1 = spread(1.5), s2 = spread(3.0);
  // sigma = 2 mm + 4 mm/m^2 z^2: 11 mm at 1.5 m, 38 mm at 3 m -> ratio ~3.5
  EXPECT_NEAR(s1, 0.002 + 0.004 * 1.5 * 1.5, 0.003);
  EXPECT_GT(s2 / s1, 2.8);
}

TEST(SimSensor, StereoReturnsNothingOnTexturelessFloor) {
  SensorModel s = makeSensor("stereo_stoc");
  s.dropout = 0;
  const Snapshot snap =
      render("lab_floor", {{"texture", "0"}, {"background", "0"}}, s, mount(0.45, 15), 4);
  for (const auto& p : snap.robot_cloud) ASSERT_FALSE(std::isfinite(p.x));
  auto count = [&](const char* texture) {
    const Snapshot t =
        render("lab_floor", {{"texture", texture}, {"background", "0"}}, s, mount(0.45, 15), 4);
    std::size_t n = 0;
    for (const auto& p : t.robot_cloud) n += std::isfinite(p.x) ? 1 : 0;
    return static_cast<double>(n);
  };
  EXPECT_NEAR(count("0.5") / count("1"), 0.5, 0.02);  // texture = chance of a disparity
}

TEST(SimSensor, SensorAndRobotFramesDifferByTheMount) {
  const SensorMount m = mount(0.45, 20, 5);
  const Snapshot s = render("lab_floor", {}, cleanSensor("sr3000"), m, 8);
  // Independent of SensorMount's own code: REP-103 pitch about y, then roll about x, sensor 0.45 m
  // up.
  const Eigen::Matrix3f R = rotY(static_cast<float>(m.pitch)) * rotX(static_cast<float>(m.roll));
  const Eigen::Vector3f t(0.f, 0.f, 0.45f);
  for (std::size_t k = 0; k < s.robot_cloud.size(); k += 97) {
    const auto& a = s.sensor_cloud[k];
    const auto& b = s.robot_cloud[k];
    if (!std::isfinite(a.x)) continue;
    const Eigen::Vector3f r = R * Eigen::Vector3f(a.x, a.y, a.z) + t;
    EXPECT_NEAR(r.x(), b.x, 1e-5);
    EXPECT_NEAR(r.y(), b.y, 1e-5);
    EXPECT_NEAR(r.z(), b.z, 1e-5);
    EXPECT_EQ(a.label, b.label);
  }
}

TEST(SimSensor, LidarSeesGroundAllAround) {
  const Snapshot s =
      render("lab_floor", {{"background", "0"}}, cleanSensor("lidar64"), mount(1.73, 0), 1);
  std::size_t behind = 0, ahead = 0;
  for (const auto& p : s.robot_cloud) {
    if (!std::isfinite(p.x)) continue;
    ASSERT_NEAR(p.z, 0.0, 1e-3);
    (p.x < 0 ? behind : ahead)++;
  }
  EXPECT_GT(behind, 10000u);
  EXPECT_GT(ahead, 10000u);
}

TEST(SimSensor, ImpossibleSensorsAreRejected) {
  SensorModel s = makeSensor("sr3000");
  s.hfov_deg = 180.0;
  EXPECT_THROW(s.validate(), std::invalid_argument);
  s = makeSensor("sr3000");
  s.width = -1;
  EXPECT_THROW(Simulator{s}, std::invalid_argument);
  s = makeSensor("sr3000");
  s.min_range = 8.0;  // above max_range
  EXPECT_THROW(s.validate(), std::invalid_argument);
  EXPECT_THROW(makeSensor("kinect"), std::invalid_argument);
  SensorMount m;
  m.height = -0.1;  // valid for the library, but the simulated sensor would be under the floor
  EXPECT_NO_THROW(m.validate());
  EXPECT_THROW(
      Simulator(makeSensor("sr3000")).render(makeScene("lab_floor", {}, 1), m, RobotPose{}, 1),
      std::invalid_argument);
}

}  // namespace
}  // namespace pcl_terrain::sim
