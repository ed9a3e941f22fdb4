// Ray casting, the sensor error models and the per-point truth.
#include <pcl_terrain/sim/dem_truth.h>
#include <pcl_terrain/sim/height_field.h>
#include <pcl_terrain/sim/random.h>
#include <pcl_terrain/sim/simulator.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

namespace pcl_terrain::sim {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr double kDeg = M_PI / 180.0;

// Random streams (what a draw is for), so adding one effect does not shift the others.
enum Stream : std::uint64_t { kScatter = 1, kValid, kNoise, kMixed, kSun, kRough };

struct PixelHit {
  float range = kNaN;  // clean range along the ray [m], NaN = no return
  int prim = -1;
  Hit hit;
};

// A rock no higher than the robot's largest step: it drives over it, as over a curb.
bool lowRock(const Primitive& p, const RobotLimits& lim) {
  return p.kind == SurfaceKind::Rock && p.step <= lim.max_step + 1e-6;
}

// A DEM has one primitive but many surfaces: kind and drivability come from the surface at the hit.
std::uint32_t demHitLabel(const Primitive& p, int prim, const Eigen::Vector3f& w,
                          const RobotLimits& lim) {
  bool drivable = false;
  const SurfaceKind kind = classifySurface(surfaceAt(*p.height_field, w.x(), w.y()), lim, drivable);
  return makeLabel(static_cast<std::uint32_t>(prim + 1), kind, drivable);
}

// Two neighbouring hits on one DEM lie on one surface unless the chord between them leaves it (an
// occlusion edge: a rock top and the ground behind it); cells alone cannot tell, every pixel hits
// another cell.
bool demContinuous(const HeightField& f, const Eigen::Vector3f& a, const Eigen::Vector3f& b,
                   double tolerance) {
  const Eigen::Vector3f m = 0.5f * (a + b);
  const float h = f.heightAt(m.x(), m.y());
  return std::isfinite(h) && std::abs(m.z() - h) <= tolerance;
}

bool drivableHit(const Scene& scene, const Primitive& p, const Hit& h, const RobotLimits& lim) {
  if (lowRock(p, lim)) return true;
  if (!p.walkable) return false;
  const double incline = std::acos(std::clamp(static_cast<double>(h.normal.z()), -1.0, 1.0));
  if (incline > lim.max_incline) return false;
  if (p.shape == Shape::PostGrid) {
    const auto& f = scene.stepfields[static_cast<std::size_t>(p.post_grid)];
    const int cell = static_cast<int>(h.face / 6);
    const int i = cell % f.nx, j = cell / f.nx;
    // 1 um slack: heights are floats, and a 0.2 m post must pass a 0.2 m limit
    return f.height(i, j) <= lim.max_step + 1e-6 && f.maxNeighbourStep(i, j) <= lim.max_step + 1e-6;
  }
  return p.step <= lim.max_step + 1e-6;
}

// Height of the slab a face belongs to above its surroundings [m].
double stepOf(const Scene& scene, const Primitive& p, const Hit& h) {
  if (p.shape != Shape::PostGrid) return p.step;
  const auto& f = scene.stepfields[static_cast<std::size_t>(p.post_grid)];
  const int cell = static_cast<int>(h.face / 6);
  return f.maxNeighbourStep(cell % f.nx, cell / f.nx);
}

}  // namespace

Simulator::Simulator(const SensorModel& sensor) : sensor_(sensor) {
  sensor_.validate();
  const int W = sensor_.width, H = sensor_.height;
  dirs_.resize(sensor_.size() * 3);
  if (sensor_.projection == Projection::Pinhole) {
    const double fx = 0.5 * W / std::tan(0.5 * sensor_.hfov_deg * kDeg);
    const double fy = 0.5 * H / std::tan(0.5 * sensor_.vfov_deg * kDeg);
    for (int v = 0; v < H; ++v)
      for (int u = 0; u < W; ++u) {
        // column 0 is the leftmost (+y), row 0 the top (+z)
        Eigen::Vector3d d(1.0, -(u + 0.5 - 0.5 * W) / fx, -(v + 0.5 - 0.5 * H) / fy);
        d.normalize();
        const std::size_t k = (static_cast<std::size_t>(v) * W + u) * 3;
        dirs_[k] = static_cast<float>(d.x());
        dirs_[k + 1] = static_cast<float>(d.y());
        dirs_[k + 2] = static_cast<float>(d.z());
      }
  } else {
    for (int v = 0; v < H; ++v) {
      const double el =
          (sensor_.vfov_top_deg -
           (H > 1 ? v * (sensor_.vfov_top_deg - sensor_.vfov_bottom_deg) / (H - 1) : 0.0)) *
          kDeg;
      for (int u = 0; u < W; ++u) {
        const double az = M_PI - 2.0 * M_PI * (u + 0.5) / W;  // from behind, sweeping left to right
        const std::size_t k = (static_cast<std::size_t>(v) * W + u) * 3;
        dirs_[k] = static_cast<float>(std::cos(el) * std::cos(az));
        dirs_[k + 1] = static_cast<float>(std::cos(el) * std::sin(az));
        dirs_[k + 2] = static_cast<float>(std::sin(el));
      }
    }
  }
}

Snapshot Simulator::render(const Scene& scene, const SensorMount& mount, const RobotPose& pose,
                           std::uint64_t seed) const {
  mount.validate();
  if (!(mount.sensorHeight() > 0.0))
    throw std::invalid_argument("sensor mount: the simulated sensor needs a height > 0 m");
  const auto t_start = std::chrono::steady_clock::now();
  const int W = sensor_.width, H = sensor_.height;
  const std::size_t N = sensor_.size();
  const Eigen::Matrix3f R_mount = mount.levellingRotation().cast<float>();  // robot <- sensor
  const Eigen::Vector3f sensor_position = mount.sensorPosition().cast<float>();
  const Eigen::Matrix3f R_yaw = rotZ(pose.yaw);
  const Eigen::Matrix3f R_ws = R_yaw * R_mount;  // world <- sensor
  const Eigen::Vector3f origin = Eigen::Vector3f(pose.x, pose.y, pose.z) + R_yaw * sensor_position;
  const double cos_cutoff = std::cos(sensor_.incidence_cutoff_deg * kDeg);

  // 1. Cast every ray; keep the clean range and what was hit.
  std::vector<PixelHit> px(N);
  for (std::size_t k = 0; k < N; ++k) {
    const Eigen::Vector3f ds(dirs_[3 * k], dirs_[3 * k + 1], dirs_[3 * k + 2]);
    Ray ray{origin, R_ws * ds};
    float best = static_cast<float>(
        sensor_.range_is_depth ? sensor_.max_range / std::max(1e-3f, ds.x()) : sensor_.max_range);
    PixelHit& p = px[k];
    Hit h;
    for (std::size_t i = 0; i < scene.primitives.size(); ++i) {
      if (intersect(scene.primitives[i], ray, 1e-4f, best, mix64(seed ^ (k * 0x9E37u + i)),
                    scene.stepfields, h)) {
        best = h.t;
        p.prim = static_cast<int>(i);
        p.hit = h;
      }
    }
    if (p.prim < 0) continue;
    const Primitive& prim = scene.primitives[static_cast<std::size_t>(p.prim)];
    const double range = p.hit.t;
    const double depth = range * ds.x();
    Rng rng(seed, kValid, k);
    const double u_valid = rng.uniform(), u_drop = rng.uniform();
    if ((sensor_.range_is_depth ? depth : range) < sensor_.min_range) continue;
    if (std::abs(p.hit.normal.dot(ray.dir)) < cos_cutoff) continue;  // grazing incidence
    if (sensor_.min_amplitude > 0.0 && prim.reflectivity / (range * range) < sensor_.min_amplitude)
      continue;
    if (sensor_.needs_texture && u_valid >= prim.texture) continue;
    if (u_drop < sensor_.dropout) continue;
    p.range = static_cast<float>(range);
  }

  // 2. Measured range: noise, surface relief, mixed pixels, sunlight.
  std::vector<float> meas(N, kNaN);
  std::vector<std::uint32_t> flags(N, 0);
  const double sun_noise = 1.0 + 4.0 * sensor_.sunlight;
  for (std::size_t k = 0; k < N; ++k) {
    if (!std::isfinite(px[k].range)) continue;
    const Primitive& prim = scene.primitives[static_cast<std::size_t>(px[k].prim)];
    const double ds_x = dirs_[3 * k];
    const double r = px[k].range;
    const double z = sensor_.range_is_depth ? r * ds_x : r;
    double sigma = sensor_.noise_base + sensor_.noise_linear * z + sensor_.noise_quadratic * z * z;
    if (sensor_.min_amplitude > 0.0)
      sigma *= std::sqrt(0.6 / std::max(0.05f, prim.reflectivity));  // dark: noisier
    sigma *= sun_noise;
    Rng rng(seed, kNoise, k);
    double m = z + sigma * rng.normal();
    if (prim.roughness > 0.f) {
      // relief sticks up towards the sensor (grass blades, gravel), deeper at grazing angles
      const float cosi = std::max(0.2f, std::abs(px[k].hit.normal.dot(Eigen::Vector3f(
                                            dirs_[3 * k], dirs_[3 * k + 1], dirs_[3 * k + 2]))));
      m -= Rng(seed, kRough, k).uniform() * prim.roughness / cosi;
    }
    meas[k] =
        static_cast<float>(sensor_.range_is_depth ? m / ds_x : m);  // back to range along the ray
  }
  const auto worldPoint = [&](std::size_t k) {
    const Eigen::Vector3f ds(dirs_[3 * k], dirs_[3 * k + 1], dirs_[3 * k + 2]);
    return Eigen::Vector3f(origin + px[k].range * (R_ws * ds));
  };
  if (sensor_.mixed_pixel_probability > 0.0) {
    // A ToF pixel's footprint straddling a depth edge integrates both surfaces: its range lies
    // between them, on neither (the "flying pixels" a preprocessor must remove).
    for (int v = 0; v < H; ++v)
      for (int u = 0; u < W; ++u) {
        const std::size_t k = static_cast<std::size_t>(v) * W + u;
        if (!std::isfinite(px[k].range)) continue;
        float other = kNaN;
        const int nb[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
        for (const auto& o : nb) {
          const int uu = u + o[0], vv = v + o[1];
          if (uu < 0 || vv < 0 || uu >= W || vv >= H) continue;
          const PixelHit& n = px[static_cast<std::size_t>(vv) * W + uu];
          // An occlusion edge: another surface behind. (A grazing floor changes range fast too, but
          // stays one surface, so its pixels average it and do not fly.)
          bool other_surface = n.prim != px[k].prim || n.hit.face != px[k].hit.face;
          const Primitive& pk = scene.primitives[static_cast<std::size_t>(px[k].prim)];
          if (other_surface && n.prim == px[k].prim && pk.shape == Shape::HeightField &&
              std::isfinite(n.range))
            other_surface = !demContinuous(*pk.height_field, worldPoint(k),
                                           worldPoint(static_cast<std::size_t>(vv) * W + uu),
                                           0.5 * sensor_.mixed_pixel_jump);
          if (std::isfinite(n.range) && other_surface &&
              n.range - px[k].range > sensor_.mixed_pixel_jump) {
            other = n.range;
            break;
          }
        }
        if (!std::isfinite(other)) continue;
        Rng rng(seed, kMixed, k);
        if (rng.uniform() >= sensor_.mixed_pixel_probability) continue;
        const double a = rng.uniform(0.1, 0.9);
        meas[k] = static_cast<float>((1.0 - a) * meas[k] + a * other);
        flags[k] |= kMixedBit;
      }
  }
  if (sensor_.sunlight > 0.0) {
    // Bright sunlight saturates the ToF demodulation: pixels report arbitrary ranges that look
    // like data (seed 000: "significantly distorted but not automatically recognizable").
    for (std::size_t k = 0; k < N; ++k) {
      Rng rng(seed, kSun, k);
      if (rng.uniform() >= sensor_.sunlight) continue;
      meas[k] = static_cast<float>(rng.uniform(sensor_.min_range, sensor_.max_range));
      flags[k] |= kCorruptedBit;
      flags[k] &= ~kMixedBit;
    }
  }

  // 3. Points, labels and the visible faces for the scene label.
  Snapshot snap;
  for (auto* cloud : {&snap.sensor_cloud, &snap.robot_cloud}) {
    cloud->width = static_cast<std::uint32_t>(W);
    cloud->height = static_cast<std::uint32_t>(H);
    cloud->is_dense = false;
    cloud->points.resize(N);
  }
  const Eigen::Matrix3f R_yaw_t = R_yaw.transpose();
  std::map<std::pair<int, std::uint32_t>, VisibleFace> faces;
  for (std::size_t k = 0; k < N; ++k) {
    pcl::PointXYZL& ps = snap.sensor_cloud.points[k];
    pcl::PointXYZL& pr = snap.robot_cloud.points[k];
    if (!std::isfinite(meas[k])) {
      ps.x = ps.y = ps.z = pr.x = pr.y = pr.z = kNaN;
      ps.label = pr.label = 0;
      continue;
    }
    const Eigen::Vector3f ds(dirs_[3 * k], dirs_[3 * k + 1], dirs_[3 * k + 2]);
    const Eigen::Vector3f s = meas[k] * ds;
    const Eigen::Vector3f r = R_mount * s + sensor_position;  // robot frame: the floor at z = 0
    std::uint32_t label = flags[k];
    const bool clean = flags[k] == 0 && std::isfinite(px[k].range);
    // Levelled, origin at the sensor: the frame the scene label's planes are measured in.
    const Eigen::Vector3f r_clean = R_mount * (px[k].range * ds);
    const bool in_region = clean && r_clean.head<2>().norm() <= rules_.max_distance;
    if (clean) {
      const Primitive& prim = scene.primitives[static_cast<std::size_t>(px[k].prim)];
      const Hit& h = px[k].hit;
      label |= prim.shape == Shape::HeightField
                   ? demHitLabel(prim, px[k].prim, worldPoint(k), limits_)
                   : makeLabel(static_cast<std::uint32_t>(px[k].prim + 1), prim.kind,
                               drivableHit(scene, prim, h, limits_));
    }
    if (in_region) {
      const Primitive& prim = scene.primitives[static_cast<std::size_t>(px[k].prim)];
      const Hit& h = px[k].hit;
      VisibleFace& f = faces[{h.planar ? px[k].prim : -1 - px[k].prim, h.planar ? h.face : 0u}];
      if (f.count == 0) {
        const Eigen::Vector3f n =
            R_yaw_t * h.normal;  // robot frame is levelled: only yaw differs from world
        const Eigen::Vector3f& p_clean = r_clean;
        f.nx = n.x();
        f.ny = n.y();
        f.nz = n.z();
        f.d = n.dot(p_clean);
        f.obstacle = !h.planar || !prim.walkable;
        const bool steep = std::abs(n.z()) < std::cos(rules_.max_terrain_incline);
        f.neutral =
            h.planar && prim.walkable && steep && stepOf(scene, prim, h) <= 2.0 * limits_.max_step;
        // A low rock is no obstacle and no plane to drive on: like a curb's riser, it counts
        // nowhere (before issue 16 every rock point counted as obstacle, whatever its height).
        if (lowRock(prim, limits_)) {
          f.obstacle = false;
          f.neutral = true;
        }
      }
      ++f.count;
    }
    ps.x = s.x();
    ps.y = s.y();
    ps.z = s.z();
    ps.label = label;
    pr.x = r.x();
    pr.y = r.y();
    pr.z = r.z();
    pr.label = label;
  }
  std::vector<VisibleFace> face_list;
  face_list.reserve(faces.size());
  for (const auto& kv : faces) face_list.push_back(kv.second);
  snap.label = computeSceneLabel(std::move(face_list), mount.sensorHeight(), limits_, rules_);
  snap.time_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t_start).count();
  return snap;
}

}  // namespace pcl_terrain::sim
