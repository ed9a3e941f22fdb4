// The seed of every ring: the ground around the sensor, from one Hough vote of the near points. It
// gives the sensor's height above the ground and the tilt of the scan, so the rings need neither an
// exact mount height nor the attitude.
#include "pcl_terrain/ground/ground_segmenter.h"

#include "ground_internal.h"

#include <algorithm>
#include <cmath>

namespace pcl_terrain {

namespace detail {

HoughSpaceSettings seedSpaceParameters(const GroundSeedSettings& seed) {
  const double window = seed.estimate_height ? 2.0 * seed.height_window : seed.height_window;
  return symmetricSpaceParameters(seed.angle_range, seed.angle_step, -window, window, 0.1);
}

namespace {

constexpr std::size_t kMinSeedSupport = 30;
constexpr double kSeedBand = 0.15;  // [m] refit band: road noise plus a crown

// The lowest height at which the points are dense: the ground under a sensor of unknown height
// (estimate_height). Histogram of 0.2 m bins, smoothed over 1 m; the lowest bin holding half the
// peak.
double lowestDenseLevel(const std::vector<float>& z, double max_height) {
  constexpr double kBin = 0.2;
  float lo = z.front(), hi = z.front();
  for (float v : z) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  hi = std::min(hi, lo + static_cast<float>(2.0 * max_height));
  const int bins = std::max(1, static_cast<int>(std::ceil((hi - lo) / kBin)) + 1);
  std::vector<int> histogram(static_cast<std::size_t>(bins), 0);
  for (float v : z) {
    const int b = static_cast<int>((v - lo) / kBin);
    if (b >= 0 && b < bins) ++histogram[static_cast<std::size_t>(b)];
  }
  std::vector<int> smooth(histogram.size(), 0);
  int peak = 0;
  for (int b = 0; b < bins; ++b) {
    for (int k = std::max(0, b - 2); k <= std::min(bins - 1, b + 2); ++k) smooth[b] += histogram[k];
    peak = std::max(peak, smooth[b]);
  }
  for (int b = 0; b < bins; ++b)
    if (2 * smooth[b] >= peak) return lo + (b + 0.5) * kBin;
  return lo;
}

}  // namespace
}  // namespace detail

GroundSegmenter::Seed GroundSegmenter::estimateSeed(const float* x, const float* y, const float* z,
                                                    std::size_t n, const Eigen::Affine3f& T) {
  const GroundSeedSettings& s = settings_.seed;
  Seed seed;
  const float r_min2 = static_cast<float>(settings_.zones.min_range * settings_.zones.min_range);
  // An evenly strided sample, deterministic: every point of scans up to 2 x kMaxSeedPoints. Where
  // the sensor's surroundings hold too few points (a survey cloud whose centre is a gap between
  // strips), the reach doubles until they do.
  const std::size_t stride = std::max<std::size_t>(1, n / (2 * detail::kMaxSeedPoints));
  for (double reach = std::min(s.range, settings_.zones.max_range);; reach *= 2.0) {
    const float r_max2 = static_cast<float>(reach * reach);
    seed_x_.clear();
    seed_y_.clear();
    seed_z_.clear();
    for (std::size_t i = 0; i < n; i += stride) {
      if (x[i] == 0.f && y[i] == 0.f && z[i] == 0.f) continue;  // no-return
      const Eigen::Vector3f q = T * Eigen::Vector3f(x[i], y[i], z[i]);
      const float r2 = q.x() * q.x() + q.y() * q.y();
      if (!q.allFinite() || r2 < r_min2 || r2 > r_max2) continue;
      seed_x_.push_back(q.x());
      seed_y_.push_back(q.y());
      seed_z_.push_back(q.z());
    }
    if (seed_x_.size() >= detail::kMinSeedSupport || reach >= settings_.zones.max_range) break;
  }
  // Thinned evenly to kMaxSeedPoints: all azimuths, not the first ones found.
  if (seed_x_.size() > detail::kMaxSeedPoints) {
    const std::size_t keep = (seed_x_.size() + detail::kMaxSeedPoints - 1) / detail::kMaxSeedPoints;
    std::size_t k = 0;
    for (std::size_t i = 0; i < seed_x_.size(); i += keep, ++k) {
      seed_x_[k] = seed_x_[i];
      seed_y_[k] = seed_y_[i];
      seed_z_[k] = seed_z_[i];
    }
    seed_x_.resize(k);
    seed_y_.resize(k);
    seed_z_.resize(k);
  }
  const bool use_prior = settings_.use_priors && has_prior_seed_;
  if (seed_x_.size() < detail::kMinSeedSupport) return use_prior ? prior_seed_ : seed;
  // The ground is expected at the mount's height (or last scan's), or searched for.
  double z0 = -settings_.mount.sensorHeight();
  if (use_prior) z0 = prior_seed_.d / prior_seed_.normal.z();
  if (s.estimate_height) z0 = detail::lowestDenseLevel(seed_z_, s.max_height);
  for (float& v : seed_z_) v -= static_cast<float>(z0);

  seed_space_.reset();
  seed_space_.vote(seed_x_.data(), seed_y_.data(), seed_z_.data(), seed_x_.size(),
                   settings_.vote.kernel);
  const detail::SurfacePick pick = detail::pickLowestSurface(
      seed_space_, seed_space_.counts().data(), seed_space_.numDistanceBins(),
      detail::kMinSeedSupport, settings_.decision.support_share);
  detail::SurfaceFit fit;
  if (!detail::refineSurface(seed_space_, pick, seed_x_.data(), seed_y_.data(), seed_z_.data(),
                             seed_x_.size(), detail::kSeedBand,
                             std::tan(s.angle_range + s.angle_step), fit) ||
      fit.inliers < detail::kMinSeedSupport)
    return use_prior ? prior_seed_ : seed;
  // z = alpha x + beta y + gamma + z0  <=>  n . p = d with n ~ (-alpha, -beta, 1).
  const Eigen::Vector3d normal(-fit.alpha, -fit.beta, 1.0);
  seed.found = true;
  seed.normal = normal.normalized();
  seed.d = (fit.gamma + z0) / normal.norm();
  return seed;
}

}  // namespace pcl_terrain
