#pragma once
/// \file grid_radon_transform.h
/// \brief The seed's modified Radon transform for a square grid of unknown pose (section III B,
/// Fig. 4/5).

#include <pcl_terrain/stepfield/offset_binner.h>

#include <Eigen/Core>

#include <cmath>

#include <cstdint>
#include <memory>
#include <vector>

namespace pcl_terrain {

/// \brief One entry of the accumulator.
struct GridRadonPeak {
  int theta_index = -1;     ///< \brief index on the theta axis
  int x_index = -1;         ///< \brief X_grid bin (offset of the u lines, in heightfield steps)
  int y_index = -1;         ///< \brief Y_grid bin (offset of the v lines, in heightfield steps)
  std::uint32_t votes = 0;  ///< \brief accumulator value
  /// \brief True if the entry addresses a real cell with votes.
  bool valid() const { return theta_index >= 0 && votes > 0; }
};

/// \brief Accumulator over (theta, X_grid, Y_grid): theta in [0, 90) deg, offsets modulo the cell.
///
/// For an edge point p (relative to the heightfield's lower-left corner) and angle theta,
/// y = -p.x sin(theta) + p.y cos(theta) is the distance of the line at angle theta through p
/// from the origin, and x = p.x cos(theta) + p.y sin(theta) that of the perpendicular line. The
/// seed increments every entry of column Y = (y mod cell) and of row X = (x mod cell) (Fig. 4 a,
/// b). Entry (theta, X, Y) therefore equals rowVotes(theta, X) + columnVotes(theta, Y); we store
/// those two 15-bin marginals per angle (2 x 90 x 15 counters instead of 90 x 15 x 15, and
/// 2 increments per point and angle instead of 30) and give the full accumulator on demand.
class GridRadonTransform {
 public:
  using Ptr = std::shared_ptr<GridRadonTransform>;
  using ConstPtr = std::shared_ptr<const GridRadonTransform>;

  /// \brief Axes: grid cell side [m], offset step [m] (the heightfield cell), theta step [rad].
  /// Throws std::invalid_argument unless all are positive, the cell is a whole multiple of the
  /// step (within 1e-6 relative), and the theta step divides 90 deg into at least one bin.
  explicit GridRadonTransform(double cell = 0.09, double step = 0.006,
                              double theta_step = M_PI / 180.0);

  /// \brief Number of angles (90 at 1 deg).
  int numTheta() const { return num_theta_; }
  /// \brief Number of offset bins per axis (cell / step: 15 by default).
  int numOffsets() const { return num_offsets_; }
  /// \brief Angle of theta index it [rad].
  double theta(int it) const { return it * theta_step_; }
  /// \brief Grid cell side [m].
  double cell() const { return cell_; }
  /// \brief Offset bin width [m].
  double step() const { return step_; }

  /// \brief Reset and vote with the points (relative to the heightfield origin) [m].
  void compute(const std::vector<Eigen::Vector2f>& points);
  /// \brief The points of the last compute(), in their order (voter ids index into this).
  const std::vector<Eigen::Vector2f>& points() const { return points_; }

  /// \brief Votes of entry (it, ix, iy) = row votes + column votes.
  std::uint32_t count(int it, int ix, int iy) const {
    return rows_[it * num_offsets_ + ix] + cols_[it * num_offsets_ + iy];
  }
  /// \brief Votes of row X = ix at angle it (points whose x mod cell falls in bin ix).
  std::uint32_t rowVotes(int it, int ix) const { return rows_[it * num_offsets_ + ix]; }
  /// \brief Votes of column Y = iy at angle it (points whose y mod cell falls in bin iy).
  std::uint32_t columnVotes(int it, int iy) const { return cols_[it * num_offsets_ + iy]; }
  /// \brief One theta slice as numOffsets() x numOffsets(), index ix * numOffsets() + iy (Fig. 5).
  std::vector<std::uint32_t> slice(int it) const;
  /// \brief The whole accumulator, index (it * numOffsets() + ix) * numOffsets() + iy.
  std::vector<std::uint32_t> accumulator() const;
  /// \brief The entry with most votes (first in theta, X, Y order on ties); invalid if no votes.
  GridRadonPeak peak() const;
  /// \brief Indices into points() of the voters of entry (it, ix, iy) (both its row and column).
  std::vector<int> voters(int it, int ix, int iy) const;

  /// \brief x and y of point p at angle it, each wrapped into [0, cell) [m].
  Eigen::Vector2d wrapped(const Eigen::Vector2f& p, int it) const;
  /// \brief Offset bin of a wrapped coordinate in [0, cell).
  int bin(double wrapped) const { return binner_.binOfWrapped(wrapped); }
  /// \brief (bin(wrapped(p, it).x()), bin(wrapped(p, it).y())), mostly without fmod.
  Eigen::Vector2i bins(const Eigen::Vector2f& p, int it) const {
    const Eigen::Vector2f r = rotated(p, it);
    return {binner_.bin(r.x()), binner_.bin(r.y())};
  }

 private:
  /// \brief x and y of p at angle it before wrapping, in float as the votes use them [m].
  Eigen::Vector2f rotated(const Eigen::Vector2f& p, int it) const {
    return {cos_[it] * p.x() + sin_[it] * p.y(), -sin_[it] * p.x() + cos_[it] * p.y()};
  }

  double cell_, step_, theta_step_;
  int num_theta_ = 0, num_offsets_ = 0;
  OffsetBinner binner_{1.0, 1.0, 1};
  std::vector<float> cos_, sin_;
  std::vector<std::uint32_t> rows_, cols_;
  std::vector<Eigen::Vector2f> points_;
  // compute()'s work buffers, kept to spare the allocations: coordinates apart, bins of one angle.
  std::vector<float> xs_, ys_;
  std::vector<int> bin_x_, bin_y_;
};

}  // namespace pcl_terrain
