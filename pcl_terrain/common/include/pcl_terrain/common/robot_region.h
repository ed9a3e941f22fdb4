#pragma once
/// \file robot_region.h
/// \brief An axis-aligned rectangle of the robot frame's ground plane (a region of interest).

namespace pcl_terrain {

/// \brief The points with x in [x_min, x_max] and y in [y_min, y_max] of the robot frame [m].
struct RobotRegion {
  double x_min = 0.0;  ///< \brief nearest x [m]
  double x_max = 0.0;  ///< \brief farthest x [m]
  double y_min = 0.0;  ///< \brief rightmost y [m]
  double y_max = 0.0;  ///< \brief leftmost y [m]

  /// \brief True if (x, y) [m] lies inside, borders included.
  bool contains(double x, double y) const {
    return x >= x_min && x <= x_max && y >= y_min && y <= y_max;
  }
  /// \brief Throws std::invalid_argument unless all four values are finite with x_min < x_max,
  /// y_min < y_max.
  void validate() const;
};

}  // namespace pcl_terrain
