#pragma once
/// \file grid_pose.h
/// \brief An infinite square grid in the plane (orientation, offsets, cell size) and its algebra.

#include <Eigen/Core>

namespace pcl_terrain {

/// \brief Square grid of lines u = offset_x + k*cell and v = offset_y + k*cell, where
/// (u, v) = R(-theta) (x, y) are the coordinates of a point in the grid-aligned frame.
///
/// Frame: the frame (x, y) is given in (robot frame unless stated, metres). A grid is unchanged by
/// moving it a whole cell, and (theta + 90 deg, ox, oy) is the same grid as (theta, -oy, ox);
/// theta is kept in [0, pi/2) and the offsets in [0, cell).
struct GridPose {
  double theta = 0.0;     ///< \brief orientation of the grid's u axis from x [rad], in [0, pi/2)
  double offset_x = 0.0;  ///< \brief position of the u lines along u [m], in [0, cell)
  double offset_y = 0.0;  ///< \brief position of the v lines along v [m], in [0, cell)
  double cell = 0.09;     ///< \brief cell side [m]

  /// \brief Grid-aligned coordinates (u, v) of the point p [m].
  Eigen::Vector2d toGrid(const Eigen::Vector2d& p) const;
  /// \brief Point in the frame from grid-aligned coordinates (u, v) [m].
  Eigen::Vector2d fromGrid(const Eigen::Vector2d& uv) const;
  /// \brief Integer cell (a, b) holding p: a = floor((u - offset_x) / cell), likewise b.
  Eigen::Vector2i cellOf(const Eigen::Vector2d& p) const;
  /// \brief Centre of cell (a, b) in the frame [m].
  Eigen::Vector2d cellCentre(int a, int b) const;
  /// \brief The same grid expressed in a frame whose origin sits at `origin` of this frame [m].
  GridPose shiftedOrigin(const Eigen::Vector2d& origin) const;
  /// \brief Bring theta into [0, pi/2) and the offsets into [0, cell) without changing the grid.
  GridPose normalised() const;
};

/// \brief Differences between two grids of the same cell size, minimised over the grids'
/// symmetries.
struct GridPoseError {
  double theta = 0.0;   ///< \brief |orientation difference| [rad], in [0, pi/4]
  double offset = 0.0;  ///< \brief max of the two |offset differences| modulo the cell [m]
};

/// \brief Compare a to b (e.g. estimate to truth); handles the 0/90 deg wrap-around. The offsets
/// are compared in a frame with its origin at `at` [m] (use the centre of the data: an angle
/// error moves the lines most far from the origin the offsets are measured from).
GridPoseError compareGrids(const GridPose& a, const GridPose& b,
                           const Eigen::Vector2d& at = Eigen::Vector2d::Zero());

/// \brief Wrap v into [0, m).
double wrapPositive(double v, double m);

}  // namespace pcl_terrain
