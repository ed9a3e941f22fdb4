// Algorithm 3 of seed 000 on a filled accumulator, and the refinement of the winning plane.
#include "pcl_terrain/hough/hough_decision.h"

#include <pcl_terrain/hough/plane_moments.h>

#include "refine_kernels.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace pcl_terrain {

// Defined here, in a file compiled for the baseline ISA, and constant-initialised: data only, so
// the AVX2 file can share it without an inline function compiled with -mavx2 (refine_kernels.h).
const std::array<std::array<std::uint32_t, 4>, 16> detail::kBandMaskPositions = []() constexpr {
  std::array<std::array<std::uint32_t, 4>, 16> t{};
  for (unsigned m = 0; m < 16; ++m)
    for (unsigned bit = 0, j = 0; bit < 4; ++bit)
      if (m & (1u << bit)) t[m][j++] = bit;
  return t;
}
();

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

// The moments of the points at[0, count) of xs, ys, zs, added in that order: each of the ten sums
// gets exactly Moments::add's terms in the same order as a loop that adds each point as it finds
// it. The SSE2 lanes only hold two sums side by side; nothing is reassociated.
// AVX2 where the CPU has it (refine_avx2.cpp: twice the lanes, the same arithmetic).
bool haveAvx2() {
  static const bool avx2 = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("popcnt");
  return avx2;
}

/// \brief Moments from the ten sums in the kernels' order (refine_kernels.h).
Moments fromSums(const double v[10]) {
  Moments m;
  m.n = v[0];
  m.x = v[1];
  m.y = v[2];
  m.z = v[3];
  m.xx = v[4];
  m.xy = v[5];
  m.xz = v[6];
  m.yy = v[7];
  m.yz = v[8];
  m.zz = v[9];
  return m;
}

Moments sumMoments(const float* xs, const float* ys, const float* zs, const std::uint32_t* at,
                   std::size_t count) {
  if (haveAvx2()) {
    double v[10];
    detail::sumMomentsAvx2(xs, ys, zs, at, count, v);
    return fromSums(v);
  }
  Moments m;
  std::size_t j = 0;
#if defined(__SSE2__)
  __m128d n_x = _mm_setzero_pd(), y_z = _mm_setzero_pd(), xx_xy = _mm_setzero_pd();
  __m128d xz_yy = _mm_setzero_pd(), yz_zz = _mm_setzero_pd();
  const __m128d one = _mm_set_sd(1.0);
  for (; j < count; ++j) {
    const std::uint32_t k = at[j];
    const __m128d px = _mm_cvtss_sd(_mm_setzero_pd(), _mm_load_ss(xs + k));
    const __m128d py = _mm_cvtss_sd(_mm_setzero_pd(), _mm_load_ss(ys + k));
    const __m128d pz = _mm_cvtss_sd(_mm_setzero_pd(), _mm_load_ss(zs + k));
    const __m128d xy = _mm_unpacklo_pd(px, py), yz = _mm_unpacklo_pd(py, pz);
    n_x = _mm_add_pd(n_x, _mm_unpacklo_pd(one, px));
    y_z = _mm_add_pd(y_z, yz);
    xx_xy = _mm_add_pd(xx_xy, _mm_mul_pd(_mm_unpacklo_pd(px, px), xy));
    xz_yy = _mm_add_pd(xz_yy, _mm_mul_pd(xy, _mm_unpacklo_pd(pz, py)));
    yz_zz = _mm_add_pd(yz_zz, _mm_mul_pd(yz, _mm_unpacklo_pd(pz, pz)));
  }
  double v[10];
  _mm_storeu_pd(v + 0, n_x);
  _mm_storeu_pd(v + 2, y_z);
  _mm_storeu_pd(v + 4, xx_xy);
  _mm_storeu_pd(v + 6, xz_yy);
  _mm_storeu_pd(v + 8, yz_zz);
  m = fromSums(v);
#endif
  for (; j < count; ++j) {
    const std::uint32_t k = at[j];
    m.add(xs[k], ys[k], zs[k]);
  }
  return m;
}

// The refinement's buffers, the thread's own and reused from frame to frame: no allocation per
// frame once they have grown to the sample sizes.
struct RefineScratch {
  static constexpr std::size_t kRemembered = 4;  // a new band pass and the three before it
  struct Pass {
    std::vector<std::uint32_t> inliers;  // sample positions, ascending: the first count
    std::size_t count = 0;
    Moments moments;
  };
  std::vector<std::uint32_t> voters;  // positions of the voters in the points
  std::vector<float> x, y, z;         // the band passes' sample, gathered (stride > 1)
  std::array<Pass, kRemembered> passes;
  std::size_t done = 0;  // band passes of this refinement so far
};

RefineScratch& refineScratch() {
  thread_local RefineScratch s;
  return s;
}

// The band passes of one refinement: the points of one evenly strided sample within a band [m] of
// a plane, and their moments. A pass first tests the whole sample (SSE2, four points a step) and
// then sums its inliers in sample order, so the moments are exactly those of the seed's loop that
// adds each point as it tests it. The walk's passes mostly find the points an earlier pass found
// (the seed's band around nearly the same plane, a settled walk): a pass whose inliers are exactly
// an earlier pass's returns that pass's moments, the same sums of the same points in the same
// order.
class BandPasses {
 public:
  BandPasses(const VotePoints& pts, std::size_t stride) : s_(refineScratch()) {
    size_ = pts.size == 0 ? 0 : (pts.size - 1) / stride + 1;
    if (stride == 1) {
      x_ = pts.x;
      y_ = pts.y;
      z_ = pts.z;
    } else {
      s_.x.resize(size_);
      s_.y.resize(size_);
      s_.z.resize(size_);
      for (std::size_t k = 0, i = 0; k < size_; ++k, i += stride) {
        s_.x[k] = pts.x[i];
        s_.y[k] = pts.y[i];
        s_.z[k] = pts.z[i];
      }
      x_ = s_.x.data();
      y_ = s_.y.data();
      z_ = s_.z.data();
    }
    for (auto& pass : s_.passes)
      if (pass.inliers.size() < size_ + 3) pass.inliers.resize(size_ + 3);
    s_.done = 0;
  }

  /// The moments of the sample points within width [m] of plane.
  Moments band(const HoughPlane& plane, double width) {
    const Eigen::Vector3d fn = plane.normal();
    // The inliers' sample positions, into the oldest pass's slot.
    Pass& pass = s_.passes[s_.done % kRemembered];
    const std::size_t count = test(fn.x(), fn.y(), fn.z(), plane.d, width, pass.inliers.data());
    pass.count = count;
    for (std::size_t back = 1; back < kRemembered && back <= s_.done; ++back) {
      const Pass& earlier = s_.passes[(s_.done - back) % kRemembered];
      if (earlier.count == count &&
          std::equal(pass.inliers.begin(), pass.inliers.begin() + count, earlier.inliers.begin())) {
        pass.moments = earlier.moments;
        ++s_.done;
        return pass.moments;
      }
    }
    pass.moments = sumMoments(x_, y_, z_, pass.inliers.data(), count);
    ++s_.done;
    return pass.moments;
  }

 private:
  static constexpr std::size_t kRemembered = RefineScratch::kRemembered;
  using Pass = RefineScratch::Pass;

  // Writes the positions k of the sample points with |n . p_k - d| <= width to out (room for
  // size_ + 3) and returns how many: the seed's test, in double, in the same order of operations.
  std::size_t test(double nx, double ny, double nz, double d, double width,
                   std::uint32_t* out) const {
    if (haveAvx2()) return detail::bandTestAvx2(x_, y_, z_, size_, nx, ny, nz, d, width, out);
    std::size_t count = 0, k = 0;
#if defined(__SSE2__)
    // Four points a step: two double lanes each, a 4-bit mask, and its positions from a table.
    const auto& positions = detail::kBandMaskPositions;
    const __m128d vnx = _mm_set1_pd(nx), vny = _mm_set1_pd(ny), vnz = _mm_set1_pd(nz);
    const __m128d vd = _mm_set1_pd(d), vw = _mm_set1_pd(width);
    const __m128d abs_mask = _mm_castsi128_pd(_mm_set1_epi64x(0x7fffffffffffffffLL));
    auto inside = [&](__m128d px, __m128d py, __m128d pz) {
      const __m128d e = _mm_sub_pd(
          _mm_add_pd(_mm_add_pd(_mm_mul_pd(vnx, px), _mm_mul_pd(vny, py)), _mm_mul_pd(vnz, pz)),
          vd);
      return _mm_movemask_pd(_mm_cmple_pd(_mm_and_pd(e, abs_mask), vw));  // NaN: outside
    };
    for (; k + 4 <= size_; k += 4) {
      const __m128 x4 = _mm_loadu_ps(x_ + k), y4 = _mm_loadu_ps(y_ + k), z4 = _mm_loadu_ps(z_ + k);
      const int lo = inside(_mm_cvtps_pd(x4), _mm_cvtps_pd(y4), _mm_cvtps_pd(z4));
      const int hi =
          inside(_mm_cvtps_pd(_mm_movehl_ps(x4, x4)), _mm_cvtps_pd(_mm_movehl_ps(y4, y4)),
                 _mm_cvtps_pd(_mm_movehl_ps(z4, z4)));
      const unsigned m = static_cast<unsigned>(lo | (hi << 2));
      const __m128i at =
          _mm_add_epi32(_mm_set1_epi32(static_cast<int>(k)),
                        _mm_loadu_si128(reinterpret_cast<const __m128i*>(positions[m].data())));
      _mm_storeu_si128(reinterpret_cast<__m128i*>(out + count), at);
      count += static_cast<std::size_t>((0x4332322132212110ULL >> (4 * m)) & 0xf);  // popcount
    }
#endif
    for (; k < size_; ++k) {
      const double px = x_[k], py = y_[k], pz = z_[k];
      out[count] = static_cast<std::uint32_t>(k);
      count += std::abs(nx * px + ny * py + nz * pz - d) <= width ? 1 : 0;
    }
    return count;
  }

  RefineScratch& s_;
  const float* x_ = nullptr;
  const float* y_ = nullptr;
  const float* z_ = nullptr;
  std::size_t size_ = 0;
};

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
  // floor(v) == target <=> target <= v < target + 1 (target a small integer, exact in float; NaN
  // fails both): the kernels' test without the floor, which SSE2 only emulates, in ~15
  // instructions. The voters are found first, then summed in their order.
  const float target_next = target + 1.0f;
  std::vector<std::uint32_t>& at = refineScratch().voters;
  if (at.size() < pts.size / first_stride + 1) at.resize(pts.size / first_stride + 1);
  std::size_t num_voters = 0;
  for (std::size_t i = 0; i < pts.size; i += first_stride) {
    const float d = (n.x() * pts.x[i] + n.y() * pts.y[i]) + n.z() * pts.z[i];
    const float v = (d - g.d_min) * g.inv_d_resolution;
    at[num_voters] = static_cast<std::uint32_t>(i);
    num_voters += (target <= v) & (v < target_next);
  }
  const Moments voters = sumMoments(pts.x, pts.y, pts.z, at.data(), num_voters);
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
  BandPasses passes(pts, second_stride);
  const Moments near = passes.band(fit, band_width);
  if (!fitPlane(near, narrow, narrow_z)) return fit;
  // Departure: more passes of the same band. A slab that cuts a gently tilted road holds a strip of
  // it, and one band around the strip's fit reaches only a little beyond the strip: the seed's
  // single refit left the 1.6-2.6 deg roads of the SemanticKITTI scans at 70-80 % of their tilt.
  // Each further pass extends the band along the plane, so the fit walks over the surface it
  // started on. Walking also drifts where two surfaces meet (a floor onto a ramp's foot, a ramp
  // onto a wall), so the walked plane replaces the seed's only if it holds clearly more points in
  // the same band and is still the winning bin's plane, within half an angle step of its
  // orientation.
  const Moments seed_band = passes.band(narrow, band_width);
  HoughPlane walked = narrow;
  for (int pass = 0; pass < kWalkPasses; ++pass) {
    HoughPlane next;
    double unused = 0;
    if (!fitPlane(passes.band(walked, band_width), next, unused)) break;
    const bool settled =
        std::abs(next.rho_x - walked.rho_x) + std::abs(next.rho_y - walked.rho_y) < 1e-4 &&
        std::abs(next.d - walked.d) < 1e-4;
    walked = next;
    if (settled) break;
  }
  const Moments walked_band = passes.band(walked, band_width);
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
                        const HoughClassifierSettings& parameters, TerrainClassification& result,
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
  // Departures (optional, see HoughClassifierSettings): the floor must also be bin_max; a bin_max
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
