#pragma once
/// \file ground_internal.h
/// \brief Private to GroundSegmenter's files: point tags and the two Hough spaces it votes in.

#include <pcl_terrain/ground/ground_segmentation_settings.h>
#include <pcl_terrain/hough/hough_space_settings.h>

#include <cstdint>

namespace pcl_terrain::detail {

/// \brief non-finite or a no-return at the origin
constexpr std::uint32_t kInvalidPoint = 0xFFFFFFFFu;
/// \brief nearer than min_range: labelled by the seed plane
constexpr std::uint32_t kNearPoint = 0xFFFFFFFEu;
constexpr std::uint32_t kFarPoint = 0xFFFFFFFDu;  ///< \brief beyond max_range: non-ground

/// \brief Height bins of the cell space: 2.4 m at 0.1 m, within one pass of the bit-sliced kernels
/// (32); fewer bins make the kernels' per-call flush cheaper, and higher ones would never be
/// ground.
constexpr int kCellBins = 24;
/// \brief Cells with fewer points vote with the portable kernel under VoteKernel::Auto (see
/// fitCell).
constexpr std::size_t kSmallCell = 48;

/// \brief Points the seed votes with at most: a plane needs thousands of points, not a whole scan
/// [count]; its strided sample holds at most twice as many before thinning.
constexpr std::size_t kMaxSeedPoints = 16384;

/// \brief Heights from d_min to d_max in bins of d_resolution [m], both angles in +-angle_range
/// at angle_step [rad]: the seed's and the cells' spaces differ only in their heights.
HoughSpaceSettings symmetricSpaceParameters(double angle_range, double angle_step, double d_min,
                                            double d_max, double d_resolution);
/// \brief The cells' space: angles +-angle_range relative to the predicted ground, heights from
/// -below in kCellBins bins of bin_size above it.
HoughSpaceSettings cellSpaceParameters(const GroundCellVoteSettings& vote);
/// \brief The seed's space: angles +-angle_range around the mount's level, heights +-height_window
/// (twice that when the height is estimated) around the expected ground, 0.1 m bins.
HoughSpaceSettings seedSpaceParameters(const GroundSeedSettings& seed);

}  // namespace pcl_terrain::detail

#include <pcl_terrain/hough/plane_moments.h>

#include <pcl_terrain/hough/plane_hough_space.h>

#include <Eigen/Core>

namespace pcl_terrain::detail {

/// \brief Moments of the points (minus origin) whose flag(i) is set, accumulated branch-free in
/// float in four interleaved lanes (the compiler may not reorder a float sum, so the lanes are
/// written out), then summed in double. Coordinates relative to a cell's centre are metres: float
/// keeps micrometres.
template <class Flag>
Moments flaggedMoments(const float* x, const float* y, const float* z, std::size_t n,
                       const Eigen::Vector3f& origin, const Flag& flag) {
  const float ox = origin.x(), oy = origin.y(), oz = origin.z();
  constexpr int L = 4;
  float s[10][L] = {};
  std::size_t i = 0;
  for (; i + L <= n; i += L) {
    for (int j = 0; j < L; ++j) {
      const float w = flag(i + j) ? 1.f : 0.f;
      const float qx = x[i + j] - ox, qy = y[i + j] - oy, qz = z[i + j] - oz;
      const float px = qx * w, py = qy * w, pz = qz * w;
      s[0][j] += w;
      s[1][j] += px;
      s[2][j] += py;
      s[3][j] += pz;
      s[4][j] += px * qx;
      s[5][j] += px * qy;
      s[6][j] += px * qz;
      s[7][j] += py * qy;
      s[8][j] += py * qz;
      s[9][j] += pz * qz;
    }
  }
  Moments m;
  for (; i < n; ++i)
    if (flag(i)) m.add(x[i] - ox, y[i] - oy, z[i] - oz);
  double* sums[10] = {&m.n, &m.x, &m.y, &m.z, &m.xx, &m.xy, &m.xz, &m.yy, &m.yz, &m.zz};
  for (int q = 0; q < 10; ++q)
    for (int j = 0; j < L; ++j) *sums[q] += s[q][j];
  return m;
}

/// \brief A surface found in an accumulator: the angle pair and the lower of the two distance bins
/// of its slab, and the votes in that slab.
struct SurfacePick {
  int pair = -1;              ///< \brief angle pair index, -1 if none
  int bin = -1;               ///< \brief lower bin of the two-bin slab
  std::uint32_t support = 0;  ///< \brief votes in the slab [count]
};

/// \brief The lowest well-supported surface: among the two-bin slabs whose lower bin is at most
/// max_bin, the lowest one holding at least min_support votes and share of the best such slab's.
/// A surface is two bins thick so that one lying on a bin edge is not split in halves.
SurfacePick pickLowestSurface(const PlaneHoughSpace& space, const std::uint32_t* counts,
                              int max_bin, std::uint32_t min_support, double share);

/// \brief A surface refined by least squares, as heights in the coordinates it was voted in:
/// z = alpha x + beta y + gamma.
struct SurfaceFit {
  double alpha = 0.0, beta = 0.0,
         gamma = 0.0;       ///< \brief slopes [m/m] and height at the origin [m]
  double rms = 0.0;         ///< \brief rms vertical distance of the inliers from it [m]
  std::size_t inliers = 0;  ///< \brief points within the band of the final fit [count]
};

/// \brief Fits the points that voted for the slab of pick (with the kernels' float arithmetic) by
/// least squares in z, then refits to the points within band [m] (vertically) of that first fit.
/// Slopes are pulled towards 0 (the orientation the space is relative to) with the weight of points
/// spread 0.25 m in each direction: a cell whose ground points lie on one scan line (one arc) has
/// no slope across that line, and keeps the predicted one. False if a fit has fewer than 3 points
/// or a slope above max_slope [m/m].
bool refineSurface(const PlaneHoughSpace& space, const SurfacePick& pick, const float* x,
                   const float* y, const float* z, std::size_t n, double band, double max_slope,
                   SurfaceFit& fit);

}  // namespace pcl_terrain::detail

namespace pcl_terrain::detail {

/// \brief Grey-level opening (erosion, then dilation) of a row-major grid of nx x ny heights [m]
/// by a square window of radius r squares (side 2 r + 1), clipped at the borders, in O(nx ny)
/// whatever r (van Herk / Gil-Werman). in holds no NaN; out must not alias in; a, b, c, d are
/// scratch of nx x ny floats each.
void openSquares(const float* in, float* out, int nx, int ny, int r, float* a, float* b, float* c,
                 float* d);

}  // namespace pcl_terrain::detail
