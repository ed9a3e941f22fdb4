/// \file map_fusion.cpp
/// \brief TraversabilityMap::integrate: bin the scan's points into cells, fuse the ground heights
/// (Kalman), then count obstacle points against the fused ground and update the evidence.

#include "pcl_terrain/ground/traversability_map.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pcl_terrain {

namespace {
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
float orZero(float v) {
  return std::isnan(v) ? 0.f : v;
}
}  // namespace

MapIntegration TraversabilityMap::integrate(const float* x, const float* y, const float* z,
                                            const std::uint8_t* labels, std::size_t n,
                                            const Eigen::Isometry3d& map_from_sensor, double time) {
  const double t0 = threadCpuMs();
  MapIntegration out;
  if (!map_from_sensor.matrix().allFinite()) return out;
  const Eigen::Vector3d sensor = map_from_sensor.translation();
  path_.push_back(sensor);
  moveTo(sensor.x(), sensor.y());
  if (++scan_ == 0) {  // the stamps wrapped after 2^32 scans: start them afresh
    std::fill(stamp_.begin(), stamp_.end(), 0u);
    scan_ = 1;
  }
  touched_.clear();
  binPoints(x, y, z, labels, n, map_from_sensor, out);
  for (const std::uint32_t i : touched_) fuseGround(i, time);
  countObstacles(labels, n);
  for (const std::uint32_t i : touched_) fuseEvidence(i);
  markFootprint(map_from_sensor);
  // The footprint's cells may hold no point of the scan (inside min_range): derive them too.
  const double inv = 1.0 / settings_.resolution;
  const double reach = 0.5 * std::hypot(settings_.footprint_length, settings_.footprint_width);
  const int sc = static_cast<int>(std::floor((sensor.x() - base_x_) * inv)) - origin_col_;
  const int sr = static_cast<int>(std::floor((sensor.y() - base_y_) * inv)) - origin_row_;
  const int k = static_cast<int>(std::ceil(reach * inv));
  bbox_[0] = std::min(bbox_[0], sc - k);
  bbox_[1] = std::min(bbox_[1], sr - k);
  bbox_[2] = std::max(bbox_[2], sc + k);
  bbox_[3] = std::max(bbox_[3], sr + k);
  updateDerived();
  out.cells = touched_.size();
  out.time_ms = threadCpuMs() - t0;
  return out;
}

MapIntegration TraversabilityMap::integrate(const pcl::PointCloud<pcl::PointXYZL>& labelled,
                                            const Eigen::Isometry3d& map_from_sensor, double time) {
  pl_.resize(labelled.size());
  for (std::size_t i = 0; i < labelled.size(); ++i)
    pl_[i] = labelled[i].label == kGroundLabel ? kGroundLabel : 0;
  return integrate<pcl::PointXYZL>(labelled, pl_, map_from_sensor, time);
}

void TraversabilityMap::binPoints(const float* x, const float* y, const float* z,
                                  const std::uint8_t* labels, std::size_t n,
                                  const Eigen::Isometry3d& map_from_sensor, MapIntegration& out) {
  cell_of_.resize(n);
  mz_.resize(n);
  const Eigen::Matrix3f R = map_from_sensor.linear().cast<float>();
  const Eigen::Vector3f t = map_from_sensor.translation().cast<float>();
  // Global cell indices relative to the window's first cell, in double once per scan so that
  // far-from-origin maps keep their precision, then per point in float offsets.
  const double inv = 1.0 / settings_.resolution;
  const float fx0 = static_cast<float>((t.x() - base_x_) * inv - origin_col_);
  const float fy0 = static_cast<float>((t.y() - base_y_) * inv - origin_row_);
  const float finv = static_cast<float>(inv);
  const float r2min = static_cast<float>(settings_.min_range * settings_.min_range);
  const float r2max = static_cast<float>(settings_.max_range * settings_.max_range);
  const float s0 = static_cast<float>(settings_.noise_base * settings_.noise_base);
  const float sa = static_cast<float>(settings_.noise_angle * settings_.noise_angle);
  int c_lo = cols_, r_lo = rows_, c_hi = -1, r_hi = -1;
  for (std::size_t k = 0; k < n; ++k) {
    cell_of_[k] = -1;
    const Eigen::Vector3f p(x[k], y[k], z[k]);
    const float r2 = p.squaredNorm();
    if (!(r2 >= r2min && r2 <= r2max)) continue;  // also drops NaN and no-returns at the origin
    const Eigen::Vector3f q = R * p;              // relative to the sensor, map axes
    const float fc = fx0 + q.x() * finv, fr = fy0 + q.y() * finv;
    if (!(fc >= 0.f && fr >= 0.f && fc < cols_ && fr < rows_)) continue;
    const int col = static_cast<int>(fc), row = static_cast<int>(fr);
    const long i = storageIndex(col, row);
    c_lo = std::min(c_lo, col);
    c_hi = std::max(c_hi, col);
    r_lo = std::min(r_lo, row);
    r_hi = std::max(r_hi, row);
    const float mz = q.z() + t.z();
    cell_of_[k] = static_cast<std::int32_t>(i);
    mz_[k] = mz;
    Scratch& s = scratch_[i];
    if (stamp_[i] != scan_) {
      stamp_[i] = scan_;
      s = Scratch();
      s.lo = mz;
      s.hi_any = -std::numeric_limits<float>::infinity();
      touched_.push_back(static_cast<std::uint32_t>(i));
    }
    s.lo = std::min(s.lo, mz);
    ++out.points;
    if (labels[k] == kGroundLabel) {
      const float w = 1.f / (s0 + sa * r2);  // sigma^2(r) = base^2 + (angle r)^2
      s.w += w;
      s.wz += w * mz;
      s.z += mz;
      s.zz += mz * mz;
      ++s.ground;
      ++out.ground_points;
    } else {
      ++s.other;
    }
  }
  bbox_[0] = c_lo;
  bbox_[1] = r_lo;
  bbox_[2] = c_hi;
  bbox_[3] = r_hi;
}

void TraversabilityMap::fuseGround(long i, double time) {
  const Scratch& s = scratch_[i];
  cell(MapLayer::Count, i) = orZero(cell(MapLayer::Count, i)) + s.ground + s.other;
  cell(MapLayer::LastSeen, i) = static_cast<float>(time);
  if (s.ground == 0) return;
  // One measurement per scan and cell: the inverse-variance mean of its ground points.
  const float zm = s.wz / s.w, vm = 1.f / s.w;
  float& e = cell(MapLayer::Elevation, i);
  float& v = cell(MapLayer::Variance, i);
  const float vmin = static_cast<float>(settings_.min_variance);
  if (std::isnan(e)) {
    e = zm;
    v = std::max(vm, vmin);
  } else {
    const float gain = v / (v + vm);
    e += gain * (zm - e);
    v = std::max((1.f - gain) * v, vmin);
  }
  if (s.ground >= 3) {
    const float mean = s.z / s.ground;
    const float spread = std::sqrt(std::max(0.f, s.zz / s.ground - mean * mean));
    float& rough = cell(MapLayer::Roughness, i);
    rough = std::isnan(rough) ? spread : 0.5f * (rough + spread);  // a short memory of the spread
  }
}

float TraversabilityMap::groundReference(long i) const {
  const float e = cellValue(MapLayer::Elevation, i);
  if (!std::isnan(e)) return e;
  // No ground in the cell (a car, a wall): the lowest known ground of the 8 neighbours, else the
  // cell's own lowest point of this scan (the base of a wall seen from afar).
  const int col = static_cast<int>(i % cols_), row = static_cast<int>(i / cols_);
  float best = std::numeric_limits<float>::infinity();
  for (int dr = -1; dr <= 1; ++dr)
    for (int dc = -1; dc <= 1; ++dc) {
      // Storage neighbours are map neighbours except across a rolling window's seam, where this
      // fallback may look at a cell of the far side: it only ever lowers the reference.
      const int c = col + dc, r = row + dr;
      if ((dc == 0 && dr == 0) || c < 0 || r < 0 || c >= cols_ || r >= rows_) continue;
      const float en = cellValue(MapLayer::Elevation, static_cast<long>(r) * cols_ + c);
      if (!std::isnan(en)) best = std::min(best, en);
    }
  return std::isfinite(best) ? std::min(best, scratch_[i].lo) : scratch_[i].lo;
}

void TraversabilityMap::countObstacles(const std::uint8_t* labels, std::size_t n) {
  for (const std::uint32_t i : touched_) scratch_[i].ref = groundReference(i);
  const float lo = static_cast<float>(settings_.obstacle_height);
  const float hi = static_cast<float>(settings_.clearance);
  for (std::size_t k = 0; k < n; ++k) {
    const std::int32_t i = cell_of_[k];
    if (i < 0) continue;
    Scratch& s = scratch_[i];
    const float h = mz_[k] - s.ref;
    if (h > hi) continue;  // overhang: the robot passes under it
    s.hi_any = std::max(s.hi_any, mz_[k]);
    if (labels[k] != kGroundLabel && h >= lo) {
      ++s.obst;
      s.hi_obst = s.obst == 1 ? mz_[k] : std::max(s.hi_obst, mz_[k]);
    }
  }
}

void TraversabilityMap::fuseEvidence(long i) {
  const Scratch& s = scratch_[i];
  if (std::isfinite(s.hi_any)) cell(MapLayer::MaxHeight, i) = s.hi_any;
  const bool hit = s.obst >= static_cast<std::uint32_t>(settings_.min_obstacle_points);
  const bool free = !hit && s.ground > 0;
  float& ev = cell(MapLayer::ObstacleEvidence, i);
  const double delta = hit ? settings_.hit_log_odds : free ? settings_.free_log_odds : 0.0;
  ev = static_cast<float>(
      std::clamp(orZero(ev) + delta, settings_.min_log_odds, settings_.max_log_odds));
  float& oh = cell(MapLayer::ObstacleHeight, i);
  if (hit)
    oh = s.hi_obst - s.ref;
  else if (ev <= 0.f)
    oh = 0.f;  // seen free often enough: whatever stood here has gone
}

void TraversabilityMap::markFootprint(const Eigen::Isometry3d& map_from_base) {
  const double L = settings_.footprint_length, W = settings_.footprint_width;
  if (L <= 0.0 || W <= 0.0 || !map_from_base.matrix().allFinite()) return;
  const Eigen::Vector3d fwd = map_from_base.linear().col(0);
  const double yaw = std::atan2(fwd.y(), fwd.x()), c = std::cos(yaw), s = std::sin(yaw);
  const Eigen::Vector3d o = map_from_base.translation();
  const double res = settings_.resolution, reach = 0.5 * std::hypot(L, W);
  for (double gy = -reach; gy <= reach; gy += 0.5 * res)
    for (double gx = -reach; gx <= reach; gx += 0.5 * res) {
      const double u = c * gx + s * gy, v = -s * gx + c * gy;  // in the robot's axes
      if (std::abs(u) > 0.5 * L || std::abs(v) > 0.5 * W) continue;
      const long i = cellIndex(o.x() + gx, o.y() + gy);
      if (i < 0) continue;
      cell(MapLayer::Driven, i) = 1.f;
      cell(MapLayer::ObstacleEvidence, i) = static_cast<float>(settings_.min_log_odds);
      cell(MapLayer::ObstacleHeight, i) = 0.f;
    }
}

}  // namespace pcl_terrain
