#include "stepfield_scene.h"

#include "support/synthetic_clouds.h"

#include <cmath>
#include <random>

namespace pcl_terrain::stepfield_test {

int Scene::patchAt(double x, double y) const {
  for (std::size_t k = 0; k < patches.size(); ++k) {
    const Patch& p = patches[k];
    if (x < p.x_min || x >= p.x_max || y < p.y_min || y >= p.y_max) continue;
    const Eigen::Vector2i ab = p.grid.cellOf({x, y});
    if (ab.x() >= p.a0 && ab.x() < p.a0 + p.na && ab.y() >= p.b0 && ab.y() < p.b0 + p.nb)
      return static_cast<int>(k);
  }
  return -1;
}

double Scene::heightAt(double x, double y) const {
  const int k = patchAt(x, y);
  if (k < 0) return 0.0;
  const Patch& p = patches[k];
  const Eigen::Vector2i ab = p.grid.cellOf({x, y});
  return p.heights[(ab.x() - p.a0) * p.nb + (ab.y() - p.b0)];
}

void fillRandomHeights(Patch& patch, std::uint32_t seed, const std::vector<double>& levels,
                       const std::vector<double>& probabilities) {
  std::mt19937 rng(seed);
  std::discrete_distribution<int> pick(probabilities.begin(), probabilities.end());
  patch.heights.resize(static_cast<std::size_t>(patch.na) * patch.nb);
  for (double& h : patch.heights) h = levels[pick(rng)];
}

void fillRandomHeights(Patch& patch, std::uint32_t seed) {
  fillRandomHeights(patch, seed, {0.05, 0.1, 0.2, 0.3, 0.4}, {0.3, 0.3, 0.2, 0.12, 0.08});
}

Scene onePatchScene(const GridPose& grid, std::uint32_t seed) {
  Patch patch;
  patch.grid = grid;
  fillRandomHeights(patch, seed);
  Scene scene;
  scene.patches.push_back(patch);
  return scene;
}

pcl::PointCloud<pcl::PointXYZ> sampleDense(const Scene& scene, const DenseSampling& s,
                                           std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, s.noise);
  std::uniform_real_distribution<double> jitter(-0.5 * s.spacing, 0.5 * s.spacing);
  std::uniform_real_distribution<double> ux(s.x_min, s.x_max), uy(s.y_min, s.y_max);
  std::vector<Eigen::Vector2d> holes;
  for (int k = 0; k < s.holes; ++k) holes.emplace_back(ux(rng), uy(rng));
  auto in_hole = [&](double x, double y) {
    for (const Eigen::Vector2d& c : holes)
      if ((Eigen::Vector2d(x, y) - c).norm() < s.hole_radius) return true;
    return false;
  };
  pcl::PointCloud<pcl::PointXYZ> cloud;
  for (double x = s.x_min; x < s.x_max; x += s.spacing) {
    for (double y = s.y_min; y < s.y_max; y += s.spacing) {
      const double px = x + jitter(rng), py = y + jitter(rng);
      const double z = scene.heightAt(px, py) + noise(rng);
      if (in_hole(px, py)) continue;
      cloud.push_back(pcl::PointXYZ(float(px), float(py), float(z)));
      // Vertical faces: where the ground drops towards -x (the side a forward sensor sees),
      // fill the face between the two heights.
      const double lower = scene.heightAt(px - s.spacing, py);
      for (double zz = lower + s.spacing; zz < scene.heightAt(px, py); zz += s.spacing)
        cloud.push_back(pcl::PointXYZ(float(px), float(py), float(zz + noise(rng))));
    }
  }
  cloud.width = static_cast<std::uint32_t>(cloud.size());
  cloud.height = 1;
  return cloud;
}

pcl::PointCloud<pcl::PointXYZ> renderSensorView(const Scene& scene, const SensorSetup& s,
                                                std::uint32_t seed, std::vector<int>* mixed) {
  synthetic::SensorSpec spec;  // 176 x 144, 47 x 39 deg: SR-3000/3100 class
  spec.pitch_deg = s.pitch_deg;
  spec.roll_deg = s.roll_deg;
  spec.noise_sigma = s.noise_sigma;
  spec.min_range = 0.3;
  spec.max_range = 7.5;
  const float h = static_cast<float>(s.sensor_height);
  pcl::PointCloud<pcl::PointXYZ> cloud = synthetic::renderHeightField(
      [&scene, h](float x, float y) { return static_cast<float>(scene.heightAt(x, y)) - h; }, spec,
      seed,
      /*sensor_frame=*/true);
  // Mixed pixels: a time-of-flight pixel straddling a depth jump returns a blend of both depths.
  std::mt19937 rng(seed ^ 0x9e3779b9u);
  std::uniform_real_distribution<float> u01(0.f, 1.f);
  const int W = static_cast<int>(cloud.width), H = static_cast<int>(cloud.height);
  pcl::PointCloud<pcl::PointXYZ> src = cloud;
  std::vector<char> done(cloud.size(), 0);
  auto range = [&](int u, int v) {
    const pcl::PointXYZ& p = src.at(u, v);
    return std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z);
  };
  for (int v = 0; v < H; ++v)
    for (int u = 0; u + 1 < W; ++u) {
      const float a = range(u, v), b = range(u + 1, v);
      const float roll = u01(rng), f = 0.2f + 0.6f * u01(rng);
      if (!std::isfinite(a) || !std::isfinite(b) || std::abs(a - b) < 0.05f ||
          roll >= s.mixed_probability)
        continue;
      // Move the nearer pixel part way towards the farther depth along its own ray.
      const int uu = a < b ? u : u + 1;
      if (done[v * W + uu]) continue;
      done[v * W + uu] = 1;
      const float near_r = std::min(a, b), far_r = std::max(a, b);
      pcl::PointXYZ& p = cloud.at(uu, v);
      const float scale = (near_r + f * (far_r - near_r)) / near_r;
      p.x *= scale;
      p.y *= scale;
      p.z *= scale;
      if (mixed) mixed->push_back(v * W + uu);
    }
  return cloud;
}

}  // namespace pcl_terrain::stepfield_test
