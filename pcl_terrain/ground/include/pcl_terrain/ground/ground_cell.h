#pragma once
/// \file ground_cell.h
/// \brief What HoughGroundSegmentation decided about one polar cell.

#include <pcl_terrain/common/enum_names.h>

#include <cstdint>
#include <optional>
#include <string>

namespace pcl_terrain {

/// \brief Class of one cell of the traversability grid.
enum class GroundCellClass : std::uint8_t {
  Unknown = 0,  ///< too few points to decide
  Floor = 1,    ///< ground, level within the ramp threshold
  Ramp = 2,     ///< ground, inclined
  /// ground whose height changes to a neighbour's by more than the step threshold (a curb)
  Step = 3,
  Obstacle = 4  ///< no ground surface, or points standing on it that block the way
};

/// \brief The names of the cell classes in JSON and label files.
constexpr auto enumNameTable(GroundCellClass) {
  return makeEnumNames<GroundCellClass>("ground cell class", "unknown",
                                        {"unknown", "floor", "ramp", "step", "obstacle"});
}

/// \brief A ground plane as heights: z = a x + b y + c [m] (ground is never vertical).
struct HeightPlane {
  double a = 0.0;  ///< \brief slope along x [m/m]
  double b = 0.0;  ///< \brief slope along y [m/m]
  double c = 0.0;  ///< \brief height at x = y = 0 [m]
  /// \brief Height of the plane at (x, y) [m].
  double at(double x, double y) const { return a * x + b * y + c; }
  /// \brief Inclination against the horizontal [rad].
  double incline() const;
};

/// \brief One cell of the traversability grid (frame: see TraversabilityGrid).
struct GroundCell {
  GroundCellClass cell_class = GroundCellClass::Unknown;  ///< \brief what the cell is
  bool passable = false;   ///< \brief drivable under the passability limits
  bool has_plane = false;  ///< \brief plane holds a ground plane (observed or predicted)
  bool observed = false;   ///< \brief the plane was fitted to this cell's own points
  HeightPlane plane;       ///< \brief the cell's ground, its lowest supported surface [m]
  /// \brief largest height change to a neighbour's ground at their boundary (signed) [m]
  double step = 0.0;
  double incline = 0.0;             ///< \brief inclination of the plane [rad]
  double roughness = 0.0;           ///< \brief rms distance of the ground points from the plane [m]
  std::uint32_t points = 0;         ///< \brief points in the cell [count]
  std::uint32_t ground_points = 0;  ///< \brief of those, labelled ground [count]
  /// \brief of those, standing between the obstacle height and the clearance [count]
  std::uint32_t blocking_points = 0;
};

}  // namespace pcl_terrain
