#pragma once
/// \file grid_frame.h
/// \brief A GridPose with its rotation evaluated once, for loops over many cells or points.

#include <pcl_terrain/stepfield/grid_pose.h>

#include <Eigen/Core>

#include <cmath>

namespace pcl_terrain {

/// \brief GridPose::toGrid() and cellOf() with cos and sin of theta taken once, not per call
/// (they were a third of the segmenter's per-cell loops); the answers are GridPose's, bit for bit.
class GridFrame {
 public:
  /// \brief The frame of grid g.
  explicit GridFrame(const GridPose& g) : g_(g), c_(std::cos(g.theta)), s_(std::sin(g.theta)) {}
  /// \brief The grid.
  const GridPose& pose() const { return g_; }
  /// \brief Grid-aligned coordinates (u, v) of the point p [m].
  Eigen::Vector2d toGrid(const Eigen::Vector2d& p) const {
    return {c_ * p.x() + s_ * p.y(), -s_ * p.x() + c_ * p.y()};
  }
  /// \brief Integer cell (a, b) holding p: a = floor((u - offset_x) / cell), likewise b.
  Eigen::Vector2i cellOf(const Eigen::Vector2d& p) const {
    const Eigen::Vector2d uv = toGrid(p);
    return {static_cast<int>(std::floor((uv.x() - g_.offset_x) / g_.cell)),
            static_cast<int>(std::floor((uv.y() - g_.offset_y) / g_.cell))};
  }

 private:
  GridPose g_;
  double c_, s_;
};

}  // namespace pcl_terrain
