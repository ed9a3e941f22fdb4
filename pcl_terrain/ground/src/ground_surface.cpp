// The two steps every Hough vote of the ground segmentation shares: pick the lowest supported
// surface of an accumulator, and refine it by least squares from its voters.
#include "ground_internal.h"

#include <algorithm>
#include <cmath>

namespace pcl_terrain::detail {

SurfacePick pickLowestSurface(const PlaneHoughSpace& space, const std::uint32_t* counts,
                              int max_bin, std::uint32_t min_support, double share) {
  const int bins = space.numDistanceBins();
  const std::size_t pairs = space.numAnglePairs();
  max_bin = std::min(max_bin, bins - 2);
  SurfacePick best;
  if (max_bin < 0) return best;
  const auto slab = [&](std::size_t k, int b) {
    const std::uint32_t* row = counts + k * static_cast<std::size_t>(bins);
    return row[b] + row[b + 1];
  };
  // The orientation: the angle pair of the best slab. Lower surfaces are looked for at that
  // orientation and its neighbours only: at a strongly tilted orientation the ground itself spreads
  // over many bins and its lowest tail would pass for a surface.
  // The best slab of each row first (a max reduction, which vectorises), then the first row that
  // holds the overall best: the pair a scan of every (pair, bin) in order would pick.
  std::size_t top_pair = 0;
  std::uint32_t top = 0;
  for (std::size_t k = 0; k < pairs; ++k) {
    const std::uint32_t* row = counts + k * static_cast<std::size_t>(bins);
    std::uint32_t row_top = 0;
    for (int b = 0; b <= max_bin; ++b) row_top = std::max(row_top, row[b] + row[b + 1]);
    if (row_top > top) {
      top = row_top;
      top_pair = k;
    }
  }
  const double threshold = std::max(static_cast<double>(min_support), share * top);
  if (top == 0 || top < threshold) return best;
  const int nx = space.numRhoX(), ny = space.numRhoY();
  const int ix = static_cast<int>(top_pair % nx), iy = static_cast<int>(top_pair / nx);
  for (int b = 0; b <= max_bin; ++b) {
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const int jx = ix + dx, jy = iy + dy;
        if (jx < 0 || jy < 0 || jx >= nx || jy >= ny) continue;
        const std::size_t k = space.anglePairIndex(jx, jy);
        const std::uint32_t s = slab(k, b);
        if (s >= threshold && s > best.support) {
          best.pair = static_cast<int>(k);
          best.bin = b;
          best.support = s;
        }
      }
    }
    if (best.pair >= 0) return best;
  }
  return best;
}

namespace {

// z = alpha x + beta y + gamma by least squares, slopes regularised towards 0 (see refineSurface).
bool solveHeights(const Moments& m, double max_slope, SurfaceFit& fit) {
  if (m.n < 3) return false;
  constexpr double kPriorSpread2 = 0.25 * 0.25;  // [m^2]
  const Eigen::Vector3d c = m.mean();
  const double suu = m.xx / m.n - c.x() * c.x(), suv = m.xy / m.n - c.x() * c.y(),
               svv = m.yy / m.n - c.y() * c.y();
  const double suh = m.xz / m.n - c.x() * c.z(), svh = m.yz / m.n - c.y() * c.z();
  Eigen::Matrix2d A;
  A << suu + kPriorSpread2, suv, suv, svv + kPriorSpread2;
  const Eigen::Vector2d slope = A.inverse() * Eigen::Vector2d(suh, svh);
  if (!(std::abs(slope.x()) <= max_slope && std::abs(slope.y()) <= max_slope)) return false;
  fit.alpha = slope.x();
  fit.beta = slope.y();
  fit.gamma = c.z() - fit.alpha * c.x() - fit.beta * c.y();
  return true;
}

}  // namespace

bool refineSurface(const PlaneHoughSpace& space, const SurfacePick& pick, const float* x,
                   const float* y, const float* z, std::size_t n, double band, double max_slope,
                   SurfaceFit& fit) {
  fit = SurfaceFit();
  if (pick.pair < 0) return false;
  const VoteGeometry& g = space.geometry();
  const float nx = g.normal_x[pick.pair], ny = g.normal_y[pick.pair], nz = g.normal_z[pick.pair];
  // The slab's two bins, with the kernels' float arithmetic (no floor call: u in [lo, hi + 1) is
  // it).
  const float lo = static_cast<float>(pick.bin), hi = static_cast<float>(pick.bin + 2);
  const Moments voters = flaggedMoments(x, y, z, n, Eigen::Vector3f::Zero(), [&](std::size_t i) {
    const float d = (nx * x[i] + ny * y[i]) + nz * z[i];
    const float u = (d - g.d_min) * g.inv_d_resolution;
    return u >= lo && u < hi;
  });
  SurfaceFit first;
  if (!solveHeights(voters, max_slope, first)) return false;
  // The slab is a bin pair of one sampled orientation: points of the real plane beyond it voted
  // elsewhere, points of other things inside it voted here. Refit to the band around the first fit.
  const float a = static_cast<float>(first.alpha), b = static_cast<float>(first.beta),
              c = static_cast<float>(first.gamma), tol = static_cast<float>(band);
  const Moments near = flaggedMoments(x, y, z, n, Eigen::Vector3f::Zero(), [&](std::size_t i) {
    return std::abs(z[i] - (a * x[i] + b * y[i] + c)) <= tol;
  });
  if (!solveHeights(near, max_slope, fit)) return false;
  fit.inliers = static_cast<std::size_t>(near.n);
  // rms of the vertical residuals from the moments: E[(z - a x - b y - g)^2].
  const Eigen::Vector3d mean = near.mean();
  const double r0 = mean.z() - fit.alpha * mean.x() - fit.beta * mean.y() - fit.gamma;
  const Eigen::Matrix3d cov = near.covariance();
  const Eigen::Vector3d w(-fit.alpha, -fit.beta, 1.0);
  fit.rms = std::sqrt(std::max(0.0, w.dot(cov * w) + r0 * r0));
  return true;
}

}  // namespace pcl_terrain::detail
