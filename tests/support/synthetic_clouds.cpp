#include "support/synthetic_clouds.h"

#include <Eigen/Geometry>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace pcl_terrain::synthetic {

namespace {
constexpr float kDeg = static_cast<float>(M_PI / 180.0);
}

pcl::PointCloud<pcl::PointXYZ> renderHeightField(const HeightField& terrain, const SensorSpec& s,
                                                 std::uint32_t seed, bool sensor_frame) {
  pcl::PointCloud<pcl::PointXYZ> cloud;
  cloud.width = s.width;
  cloud.height = s.height;
  cloud.is_dense = false;
  cloud.points.resize(static_cast<std::size_t>(s.width) * s.height);
  const Eigen::Matrix3f attitude =
      (Eigen::AngleAxisf(static_cast<float>(s.pitch_deg) * kDeg, Eigen::Vector3f::UnitY()) *
       Eigen::AngleAxisf(static_cast<float>(s.roll_deg) * kDeg, Eigen::Vector3f::UnitX()))
          .toRotationMatrix();
  std::mt19937 rng(seed);
  std::normal_distribution<float> gauss(0.f, 1.f);
  std::uniform_real_distribution<float> uniform(0.f, 1.f);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float tan_h = std::tan(0.5f * static_cast<float>(s.hfov_deg) * kDeg);
  const float tan_v = std::tan(0.5f * static_cast<float>(s.vfov_deg) * kDeg);
  const float step = 0.01f;  // ray-march step [m]
  for (int v = 0; v < s.height; ++v) {
    for (int u = 0; u < s.width; ++u) {
      // Pixel (0,0) is top-left; u grows to the right (-y), v grows downward (-z).
      const float a = (2.f * (u + 0.5f) / s.width - 1.f) * tan_h;
      const float b = (2.f * (v + 0.5f) / s.height - 1.f) * tan_v;
      const Eigen::Vector3f dir_s = Eigen::Vector3f(1.f, -a, -b).normalized();
      const Eigen::Vector3f dir = attitude * dir_s;
      float hit = -1.f;
      float prev_t = 0.f;
      for (float t = static_cast<float>(s.min_range); t <= s.max_range; t += step) {
        const Eigen::Vector3f p = dir * t;
        if (p.z() <= terrain(p.x(), p.y())) {
          // Bisect between prev_t and t for the crossing.
          float lo = prev_t, hi = t;
          for (int i = 0; i < 12; ++i) {
            const float mid = 0.5f * (lo + hi);
            const Eigen::Vector3f q = dir * mid;
            (q.z() <= terrain(q.x(), q.y()) ? hi : lo) = mid;
          }
          hit = hi;
          break;
        }
        prev_t = t;
      }
      // Draw the random numbers for every pixel so noise does not depend on the scene.
      const float noise = gauss(rng);
      const float drop = uniform(rng);
      pcl::PointXYZ& out = cloud.at(u, v);
      if (hit < s.min_range || drop < s.dropout) {
        out.x = out.y = out.z = nan;
        continue;
      }
      const float range = hit + noise * static_cast<float>(s.noise_sigma) * hit;
      const Eigen::Vector3f p = (sensor_frame ? dir_s : dir) * range;
      out.x = p.x();
      out.y = p.y();
      out.z = p.z();
    }
  }
  return cloud;
}

HeightField floorScene(float h) {
  return [h](float, float) { return -h; };
}

HeightField rampScene(float h, float x0, float angle_deg) {
  const float slope = std::tan(angle_deg * kDeg);
  return [=](float x, float) { return x < x0 ? -h : -h + (x - x0) * slope; };
}

HeightField stepScene(float h, float x0, float step) {
  return [=](float x, float) { return x < x0 ? -h : -h + step; };
}

HeightField wallScene(float h, float x0) {
  return [=](float x, float) { return x < x0 ? -h : 3.f; };
}

HeightField clutterScene(float h, std::uint32_t seed) {
  struct Box {
    float x0, x1, y0, y1, top;
  };
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> ux(0.8f, 4.f), uy(-2.f, 2.f), us(0.15f, 0.6f),
      uh(0.1f, 0.8f);
  std::vector<Box> boxes;
  for (int i = 0; i < 40; ++i) {
    const float x = ux(rng), y = uy(rng), sx = us(rng), sy = us(rng);
    boxes.push_back({x, x + sx, y, y + sy, -h + uh(rng)});
  }
  return [=](float x, float y) {
    float z = -h;
    for (const Box& b : boxes)
      if (x >= b.x0 && x < b.x1 && y >= b.y0 && y < b.y1) z = std::max(z, b.top);
    return z;
  };
}

pcl::PointCloud<pcl::PointXYZ> randomCloud(std::size_t n, std::uint32_t seed, float extent) {
  pcl::PointCloud<pcl::PointXYZ> cloud;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-extent, extent);
  for (std::size_t i = 0; i < n; ++i) cloud.push_back(pcl::PointXYZ(u(rng), u(rng), u(rng)));
  return cloud;
}

}  // namespace pcl_terrain::synthetic
