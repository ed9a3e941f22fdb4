#include "map_drive.h"

#include "ground_scenes.h"

#include <pcl_terrain/sim/label.h>
#include <pcl_terrain/sim/primitive.h>
#include <pcl_terrain/sim/simulator.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace pcl_terrain::test {

namespace {
constexpr float kTop = 100.f;  // vertical truth rays start this high [m]
bool groundKind(sim::SurfaceKind k) {
  return k == sim::SurfaceKind::Ground || k == sim::SurfaceKind::Ramp ||
         k == sim::SurfaceKind::Platform;
}
}  // namespace

DriveScan renderAt(const sim::Scene& scene, const sim::SensorModel& sensor,
                   const sim::RobotPose& pose, double height, std::uint64_t seed) {
  SensorMount mount;
  mount.height = height;
  return renderAt(scene, sensor, pose, mount, seed);
}

DriveScan renderAt(const sim::Scene& scene, const sim::SensorModel& sensor,
                   const sim::RobotPose& pose, const SensorMount& mount, std::uint64_t seed) {
  const sim::Snapshot shot = sim::Simulator(sensor).render(scene, mount, pose, seed);
  DriveScan out;
  const auto& src = shot.sensor_cloud;
  out.cloud.resize(src.size());
  out.cloud.width = src.width;
  out.cloud.height = src.height;
  out.cloud.is_dense = src.is_dense;
  out.labels.resize(src.size());
  for (std::size_t i = 0; i < src.size(); ++i) {
    out.cloud[i].x = src[i].x;
    out.cloud[i].y = src[i].y;
    out.cloud[i].z = src[i].z;
    out.labels[i] = std::isfinite(src[i].x) && isGroundKind(src[i].label) ? 1 : 0;
  }
  // world <- robot (pose) <- sensor (mount), as the simulator composes them.
  out.map_from_sensor = Eigen::Translation3d(pose.x, pose.y, pose.z) *
                        Eigen::AngleAxisd(pose.yaw, Eigen::Vector3d::UnitZ()) *
                        mount.robotFromSensor();
  return out;
}

namespace {
// Highest surface at (x, y) among the primitives `keep` accepts, or NaN.
template <typename Keep>
float highest(const sim::Scene& scene, float x, float y, float floor_z, const Keep& keep) {
  sim::Ray ray;
  ray.origin = Eigen::Vector3f(x, y, kTop);
  ray.dir = -Eigen::Vector3f::UnitZ();
  float best = std::numeric_limits<float>::infinity();
  for (const sim::Primitive& p : scene.primitives) {
    if (!keep(p)) continue;
    sim::Hit hit;
    if (sim::intersect(p, ray, 0.f, kTop - floor_z, 0, scene.stepfields, hit) && hit.t < best)
      best = hit.t;
  }
  return std::isfinite(best) ? kTop - best : std::numeric_limits<float>::quiet_NaN();
}
}  // namespace

float truthGround(const sim::Scene& scene, float x, float y) {
  return highest(scene, x, y, -50.f, [](const sim::Primitive& p) { return groundKind(p.kind); });
}

float truthObstacle(const sim::Scene& scene, float x, float y) {
  const float g = truthGround(scene, x, y);
  if (std::isnan(g)) return g;
  const float top = highest(scene, x, y, g, [](const sim::Primitive& p) {
    return !groundKind(p.kind) && p.shape != sim::Shape::Scatter;
  });
  return top > g ? top - g : std::numeric_limits<float>::quiet_NaN();
}

std::vector<std::uint8_t> segmentedLabels(GroundSegmenter& segmenter,
                                          const pcl::PointCloud<pcl::PointXYZ>& cloud) {
  std::vector<float> x, y, z;
  x.reserve(cloud.size());
  y.reserve(cloud.size());
  z.reserve(cloud.size());
  for (const auto& p : cloud) {
    x.push_back(p.x);
    y.push_back(p.y);
    z.push_back(p.z);
  }
  GroundSegmentationResult result;
  segmenter.segment(x.data(), y.data(), z.data(), x.size(), result);
  return segmenter.labels();
}

double quantile(std::vector<float> v, double q) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  const std::size_t k = std::min(v.size() - 1, static_cast<std::size_t>(q * v.size()));
  std::nth_element(v.begin(), v.begin() + static_cast<long>(k), v.end());
  return v[k];
}

}  // namespace pcl_terrain::test
