#pragma once
/// \file grid_regions.h
/// \brief Which edge points lie on a found grid, and which grid cells those edges outline.

#include <pcl_terrain/stepfield/grid_frame.h>
#include <pcl_terrain/stepfield/grid_pose.h>
#include <pcl_terrain/stepfield/grid_radon_transform.h>

#include <Eigen/Core>

#include <cstdint>
#include <unordered_map>
#include <vector>

namespace pcl_terrain {

/// \brief Edge counts per grid cell (a, b), keyed by packCell(a, b).
using GridCellCounts = std::unordered_map<std::int64_t, int>;

/// \brief Key of grid cell (a, b) in a GridCellCounts.
inline std::int64_t packCell(int a, int b) {
  // Through the unsigned type: shifting a negative int64 left is undefined behaviour (UBSan flagged
  // it).
  return static_cast<std::int64_t>(
      (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
      static_cast<std::uint32_t>(b));
}

/// \brief The last grid cell asked about and the answer for it: neighbouring heightfield cells
/// mostly fall in the same grid cell (15 x 15 of them share one), so a loop over them in order
/// skips most of its hash lookups, with the same answers.
template <typename Value>
class LastCellMemo {
 public:
  /// \brief The answer for key (a packCell()), from lookup() unless key was the last one asked.
  template <typename Lookup>
  Value get(std::int64_t key, const Lookup& lookup) {
    if (!valid_ || key != key_) {
      key_ = key;
      value_ = lookup();
      valid_ = true;
    }
    return value_;
  }

 private:
  std::int64_t key_ = 0;
  Value value_{};
  bool valid_ = false;
};

/// \brief Indices of the points lying within tolerance [m] of a line of grid g (same frame as g).
/// With directions (gradient direction per point [rad]) a point must also have its gradient
/// within angle_tolerance [rad] of the normal of that line: an edge crossing the line at an angle
/// (another patch's edge, a corner) lies on it only by chance.
std::vector<int> supportingPoints(const std::vector<Eigen::Vector2f>& points, const GridPose& g,
                                  double tolerance, const std::vector<float>* directions = nullptr,
                                  double angle_tolerance = M_PI);

/// \brief Distance [m] of point p (gradient direction [rad], or NaN to skip the check) to the
/// nearest line of g that it supports, +inf if it supports none (see supportingPoints).
double supportDistance(const Eigen::Vector2f& p, float direction, const GridPose& g,
                       double tolerance, double angle_tolerance);
/// \brief supportDistance() for loops over many points: the grid's rotation evaluated once [m].
double supportDistance(const Eigen::Vector2f& p, float direction, const GridFrame& g,
                       double tolerance, double angle_tolerance);

/// \brief For each grid cell, how many supporting points lie on its border: a point on a u
/// line counts for the two cells it separates, likewise for v lines.
GridCellCounts borderSupport(const std::vector<Eigen::Vector2f>& points,
                             const std::vector<int>& support, const GridPose& g, double tolerance);

/// \brief Sub-step angle of the peak [rad]: parabola through the best slice votes at the peak's
/// angle and its two neighbours (theta wraps at 90 deg; a slice's maximum is symmetric in X, Y).
double refineTheta(const GridRadonTransform& transform, const GridRadonPeak& peak);

/// \brief Refine the peak's offsets below one bin: the voters within one bin of the peak row /
/// column (chosen at the peak's angle) and the circular mean of their coordinates wrapped at
/// angle theta [rad] (the refined angle) [m, in [0, cell)].
Eigen::Vector2d refineOffsets(const GridRadonTransform& transform, const GridRadonPeak& peak,
                              double theta);

}  // namespace pcl_terrain
