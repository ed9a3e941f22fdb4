// Algorithm 3 of seed 000 on a filled accumulator, and the refinement of the winning plane.
#include "pcl_terrain/hough/hough_decision.h"

#include <pcl_terrain/hough/plane_moments.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace pcl_terrain {

HoughPlane binPlane(const PlaneHoughSpace& space, const HoughBin& bin) {
  HoughPlane plane;
  if (!bin.valid()) return plane;
  plane.rho_x = space.rhoX(bin.rho_x_index);
  plane.rho_y = space.rhoY(bin.rho_y_index);
  plane.d = space.distanceBinCenter(bin.distance_index);
  return plane;
}

namespace {

constexpr std::size_t kFirstFitSamples = 2048;   // points examined for the voters' fit
constexpr std::size_t kSecondFitSamples = 8192;  // points examined for the band fits
constexpr std::size_t kCheckSamples = 8192;      // points examined by the obstacle check
constexpr int kWalkPasses = 8;                   // further passes of the band, at most
constexpr double kWalkGain = 1.1;  // the walked plane must hold 10 % more points in the band

using detail::Moments;

// Least-squares plane of the moments in the seed's parameters: the smallest eigenvector of the
// covariance.
bool fitPlane(const Moments& m, HoughPlane& plane, double& mean_z) {
  detail::MomentPlane fit;
  if (!detail::fitMomentPlane(m, fit)) return false;  // fewer than 3 points, or vertical
  const Eigen::Vector3d& n = fit.normal;
  plane.rho_x = std::atan(n.x() / n.z());
  plane.rho_y = std::atan(n.y() / n.z());
  plane.d = plane.normal().dot(fit.mean);
  mean_z = fit.mean.z();
  return true;
}

// The points of a strided sample within band [m] of plane.
Moments band(const VotePoints& pts, std::size_t stride, const HoughPlane& plane, double band) {
  const Eigen::Vector3d fn = plane.normal();
  Moments near;
  for (std::size_t i = 0; i < pts.size; i += stride) {
    const double px = pts.x[i], py = pts.y[i], pz = pts.z[i];
    if (std::abs(fn.x() * px + fn.y() * py + fn.z() * pz - plane.d) <= band) near.add(px, py, pz);
  }
  return near;
}

}  // namespace

HoughPlane refinePlane(const PlaneHoughSpace& space, const HoughBin& bin, const VotePoints& pts,
                       double band_width, std::size_t& inliers, double& mean_z) {
  HoughPlane plane = binPlane(space, bin);
  mean_z = plane.d;
  inliers = 0;
  if (!bin.valid()) return plane;
  // The voters, selected with exactly the kernels' float arithmetic (see vote_kernel.h).
  const Eigen::Vector3f n = space.normal(bin.rho_x_index, bin.rho_y_index);
  const VoteGeometry& g = space.geometry();
  const float target = static_cast<float>(bin.distance_index);
  // A plane fit needs thousands of points, not all of a frame: each pass looks at an evenly
  // strided, deterministic sample (every point of clouds up to the sample size), which keeps the
  // refinement from costing more than the vote itself on large frames.
  const std::size_t first_stride = (pts.size + kFirstFitSamples - 1) / kFirstFitSamples;
  const std::size_t second_stride = (pts.size + kSecondFitSamples - 1) / kSecondFitSamples;
  Moments voters;
  for (std::size_t i = 0; i < pts.size; i += first_stride) {
    const float d = (n.x() * pts.x[i] + n.y() * pts.y[i]) + n.z() * pts.z[i];
    if (std::floor((d - g.d_min) * g.inv_d_resolution) == target)
      voters.add(pts.x[i], pts.y[i], pts.z[i]);
  }
  HoughPlane fit;
  double z = 0;
  if (!fitPlane(voters, fit, z)) {
    inliers = static_cast<std::size_t>(voters.n) * first_stride;
    return plane;
  }
  inliers = static_cast<std::size_t>(voters.n) * first_stride;
  mean_z = z;
  // A bin is a slab of the plane's width: points of the real plane straddling the bin edge voted
  // elsewhere, and clutter inside the slab voted here. One more fit to the band around the first
  // fit fixes both (the seed's refinement).
  HoughPlane narrow;
  double narrow_z = 0;
  const Moments near = band(pts, second_stride, fit, band_width);
  if (!fitPlane(near, narrow, narrow_z)) return fit;
  // Departure: more passes of the same band. A slab that cuts a gently tilted road holds a strip of
  // it, and one band around the strip's fit reaches only a little beyond the strip: the seed's
  // single refit left the 1.6-2.6 deg roads of the SemanticKITTI scans at 70-80 % of their tilt.
  // Each further pass extends the band along the plane, so the fit walks over the surface it
  // started on. Walking also drifts where two surfaces meet (a floor onto a ramp's foot, a ramp
  // onto a wall), so the walked plane replaces the seed's only if it holds clearly more points in
  // the same band and is still the winning bin's plane, within half an angle step of its
  // orientation.
  const Moments seed_band = band(pts, second_stride, narrow, band_width);
  HoughPlane walked = narrow;
  for (int pass = 0; pass < kWalkPasses; ++pass) {
    HoughPlane next;
    double unused = 0;
    if (!fitPlane(band(pts, second_stride, walked, band_width), next, unused)) break;
    const bool settled =
        std::abs(next.rho_x - walked.rho_x) + std::abs(next.rho_y - walked.rho_y) < 1e-4 &&
        std::abs(next.d - walked.d) < 1e-4;
    walked = next;
    if (settled) break;
  }
  const Moments walked_band = band(pts, second_stride, walked, band_width);
  const double half_step = 0.5 * space.parameters().angular_resolution + 1e-9;
  const bool same_bin = std::abs(walked.rho_x - space.rhoX(bin.rho_x_index)) <= half_step &&
                        std::abs(walked.rho_y - space.rhoY(bin.rho_y_index)) <= half_step;
  HoughPlane final_plane;
  double final_z = 0;
  if (!same_bin || walked_band.n < kWalkGain * seed_band.n ||
      !fitPlane(walked_band, final_plane, final_z)) {
    inliers = static_cast<std::size_t>(near.n) * second_stride;
    mean_z = narrow_z;
    return narrow;
  }
  inliers = static_cast<std::size_t>(walked_band.n) * second_stride;
  mean_z = final_z;
  return final_plane;
}

double offPlaneShare(const VotePoints& pts, const HoughPlane& plane, double sensor_height,
                     const ObstacleCheck& check) {
  return offPlaneStats(pts, plane, sensor_height, check, deg2rad(90.0)).share;
}

OffPlaneStats offPlaneStats(const VotePoints& pts, const HoughPlane& plane, double sensor_height,
                            const ObstacleCheck& check, double max_incline) {
  const std::size_t stride = (pts.size + kCheckSamples - 1) / kCheckSamples;
  // A plane steeper than the check's limit (a wall the refinement locked onto) supports nothing:
  // the floor is then the only support.
  const bool plane_supports = plane.inclination() <= check.max_support_incline;
  const Eigen::Vector3f n =
      plane_supports ? Eigen::Vector3f(plane.normal().cast<float>()) : Eigen::Vector3f::UnitZ();
  const float d = plane_supports ? static_cast<float>(plane.d) : static_cast<float>(-sensor_height);
  const float floor_z = static_cast<float>(-sensor_height);
  const float reach2 = static_cast<float>(check.look_ahead * check.look_ahead);
  const float off = static_cast<float>(check.min_height);
  std::size_t in_reach = 0, standing_off = 0;
  Moments standing;  // of the standing-off points, for the terrain-plane test
  for (std::size_t i = 0; i < pts.size; i += stride) {
    const float x = pts.x[i], y = pts.y[i], z = pts.z[i];
    // Non-finite points fail this comparison and are skipped.
    if (!(x * x + y * y <= reach2) || !std::isfinite(z)) continue;
    ++in_reach;
    // Signed heights above the floor and above the plane (both normals point up). A point between
    // the two (the flat top beyond a ramp, the face of a curb) is terrain; one above both or below
    // both by more than the step limit stands off the ground.
    const float above_floor = z - floor_z;
    const float above_plane = (n.x() * x + n.y() * y) + n.z() * z - d;
    const bool above_both = above_floor > off && above_plane > off;
    const bool below_both = above_floor < -off && above_plane < -off;
    if (above_both || below_both) {
      ++standing_off;
      standing.add(x, y, z);
    }
  }
  OffPlaneStats stats;
  stats.share = in_reach ? static_cast<double>(standing_off) / static_cast<double>(in_reach) : 0.0;
  // One plane through the standing-off points (smallest eigenvalue of their covariance = variance
  // along its normal): a ramp or a curb top beyond the floor is terrain; a box front, a post, a
  // bush or scattered rubble is not.
  if (check.max_terrain_rms > 0.0 && standing.n >= 30) {
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(standing.covariance());
    stats.rms = std::sqrt(std::max(0.0, solver.eigenvalues()(0)));
    stats.inclination = std::acos(std::min(1.0, std::abs(solver.eigenvectors().col(0).z())));
    stats.one_terrain_plane =
        stats.rms <= check.max_terrain_rms && stats.inclination <= max_incline;
  }
  return stats;
}

bool applyObstacleCheck(TerrainClassification& result, double max_share) {
  if (result.terrain_class == TerrainClass::Obstacle || result.off_plane_is_terrain ||
      !(result.off_plane_share > max_share))
    return false;
  result.terrain_class = TerrainClass::Obstacle;
  result.passable = false;
  result.obstacle_by_check = true;
  return true;
}

void decideTerrainClass(const PlaneHoughSpace& space, const VotePoints& pts,
                        const HoughClassifierParameters& parameters, TerrainClassification& result,
                        std::size_t finite_points) {
  const DecisionThresholds& t = parameters.thresholds;
  if (finite_points == static_cast<std::size_t>(-1)) finite_points = pts.size;
  const double num_points = static_cast<double>(finite_points);
  const double height = parameters.mount.sensorHeight();

  result.points = finite_points;
  result.floor_bin = HoughBin{space.rhoXIndex(0.0), space.rhoYIndex(0.0),
                              space.distanceBin(static_cast<float>(-height))};
  result.floor_hits = result.floor_bin.valid() ? space.count(result.floor_bin) : 0;
  result.max_bin = space.maxBin();
  result.max_hits = result.max_bin.valid() ? space.count(result.max_bin) : 0;
  result.peak_bins = space.binsAbove(t.t_m);
  result.status = Status::Ok;

  // Algorithm 3, in the seed's order; the first assignment wins.
  const double band = 0.5 * space.parameters().d_resolution;
  double mean_z = 0.0;
  auto refineAt = [&](const HoughBin& bin) {
    result.bin_plane = binPlane(space, bin);
    result.plane = refinePlane(space, bin, pts, band, result.plane_inliers, mean_z);
  };
  // Height of the refined plane under the robot, relative to the robot's floor [m].
  auto stepUnderRobot = [&] {
    const Eigen::Vector3d n = result.plane.normal();
    return n.z() > 1e-9 ? result.plane.d / n.z() + height : mean_z + height;
  };
  // Departures (optional, see HoughClassifierParameters): the floor must also be bin_max; a bin_max
  // holding a dominant share is one plane whatever the number of peaks.
  const bool floor_leads = !parameters.floor_must_lead || result.floor_hits >= result.max_hits;
  const bool dominant =
      parameters.dominant_share > 0.0 && result.max_hits > parameters.dominant_share * num_points;
  if (floor_leads && result.floor_hits > t.t_h * num_points) {
    result.terrain_class = TerrainClass::Floor;
    refineAt(result.floor_bin);
  } else if (result.max_bin.valid() &&
             (result.peak_bins < static_cast<std::size_t>(t.t_n) || dominant) &&
             result.max_hits > t.t_p * num_points) {
    refineAt(result.max_bin);
    const bool horizontal = result.max_bin.rho_x_index == result.floor_bin.rho_x_index &&
                            result.max_bin.rho_y_index == result.floor_bin.rho_y_index;
    // type(bin_max). Departure from the seed: a horizontal bin's level is judged from the refined
    // plane's height under the robot, not from the bin's d. Ground that rises or falls slightly
    // ahead (1.4 deg on SemanticKITTI scan 000750) spreads over several d bins and its densest one
    // is not the one under the robot, which the seed would call a plateau or canyon.
    const double step = stepUnderRobot();
    if (!horizontal) {
      result.terrain_class = TerrainClass::Ramp;
    } else if (std::abs(step) < band) {
      result.terrain_class = TerrainClass::Floor;
    } else {
      result.terrain_class = step > 0 ? TerrainClass::Plateau : TerrainClass::Canyon;
    }
  } else {
    result.terrain_class = TerrainClass::Obstacle;
    refineAt(result.max_bin);
  }
  result.inclination = result.plane.inclination();
  result.step_height = stepUnderRobot();
  // Departure (optional): a horizontal bin whose voters lie on an inclined plane is that ramp.
  if (parameters.ramp_from_refined_plane && result.terrain_class != TerrainClass::Obstacle &&
      result.inclination >= parameters.ramp_min_incline)
    result.terrain_class = TerrainClass::Ramp;

  const PassabilityLimits& lim = parameters.limits;
  switch (result.terrain_class) {
    case TerrainClass::Floor:
      result.passable = true;
      break;
    case TerrainClass::Plateau:
    case TerrainClass::Canyon:
      result.passable = std::abs(result.step_height) <= lim.max_step;
      break;
    case TerrainClass::Ramp:
      result.passable = result.inclination <= lim.max_incline;
      break;
    case TerrainClass::Obstacle:
      result.passable = false;
      break;
  }
  // Departure (optional): obstacles standing on the ground the tree called drivable.
  if (parameters.obstacle_check.enabled && result.terrain_class != TerrainClass::Obstacle) {
    const OffPlaneStats stats =
        offPlaneStats(pts, result.plane, height, parameters.obstacle_check, lim.max_incline);
    result.off_plane_share = stats.share;
    result.off_plane_is_terrain = stats.one_terrain_plane;
    applyObstacleCheck(result, parameters.obstacle_check.max_share);
  }
}

}  // namespace pcl_terrain
