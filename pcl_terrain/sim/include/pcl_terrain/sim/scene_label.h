#pragma once
/// \file scene_label.h
/// \brief The snapshot's terrain class, computed from the geometry the sensor actually saw.

#include <pcl_terrain/common/terrain_class.h>

#include <cmath>
#include <cstdint>
#include <vector>

namespace pcl_terrain::sim {

/// \brief What the robot can drive (seed 000, 2.3.1: steps > 0.2 m and ramps > 35 deg are not
/// passable).
struct RobotLimits {
  double max_step = 0.2;                   ///< \brief largest passable step [m]
  double max_incline = 35.0 * M_PI / 180;  ///< \brief largest passable incline [rad]
};

/// \brief Thresholds that turn visible surfaces into a class.
struct SceneLabelRules {
  /// \brief more visible obstacle surface than this -> obstacle [fraction]
  double max_obstacle_share = 0.25;
  /// \brief the dominant plane must cover at least this -> else obstacle [fraction]
  double min_dominant_share = 0.4;
  /// \brief steeper planes count as obstacle surface [rad]
  double max_terrain_incline = 45.0 * M_PI / 180;
  /// \brief flatter planes are floor/plateau/canyon [rad]
  double ramp_min_incline = 5.0 * M_PI / 180;
  double floor_tolerance = 0.05;  ///< \brief |height - robot ground| within this is floor [m]
  /// \brief faces merge into one surface within this angle [rad]
  double coplanar_angle = 2.0 * M_PI / 180;
  double coplanar_offset = 0.03;  ///< \brief ... and this offset [m]
  std::size_t min_points = 50;    ///< \brief fewer clean returns -> label not valid [count]
  /// \brief only surfaces within this horizontal distance of the sensor count: the question is
  /// whether the ground ahead is drivable, and a building 10 m away does not block it [m]
  double max_distance = 4.0;
};

/// \brief The visible points of one planar face, in the robot frame (origin at the sensor,
/// levelled).
struct VisibleFace {
  double nx = 0, ny = 0, nz = 1;  ///< \brief unit normal, pointing up/out
  double d = 0;                   ///< \brief plane offset: n . p = d [m]
  std::size_t count = 0;          ///< \brief points on it [count]
  bool obstacle = false;  ///< \brief non-planar or not terrain (vegetation, rock, cylinder, cloth)
  /// \brief riser of a low terrain slab (curb edge, post side): counted nowhere
  bool neutral = false;
};

/// \brief The result: a class, passability and why.
struct SceneLabel {
  bool valid = false;  ///< \brief enough clean returns to say anything
  TerrainClass terrain_class = TerrainClass::Obstacle;  ///< \brief class of the frame
  bool passable = false;                                ///< \brief drivable under RobotLimits
  double dominant_share = 0.0;  ///< \brief share of the dominant plane [fraction]
  double obstacle_share = 0.0;  ///< \brief share of obstacle surface [fraction]
  double incline = 0.0;         ///< \brief dominant plane's incline [rad]
  double step = 0.0;            ///< \brief dominant plane's height above the robot's ground [m]
  std::size_t points = 0;       ///< \brief clean returns used [count]
};

/// \brief Ignores neutral faces, merges coplanar faces and decides: obstacle if obstacle surface >
/// max_obstacle_share or the dominant terrain plane < min_dominant_share; else ramp if inclined,
/// floor/plateau/canyon by height. sensor_height [m] puts the robot's ground at z = -sensor_height.
SceneLabel computeSceneLabel(std::vector<VisibleFace> faces, double sensor_height,
                             const RobotLimits& limits, const SceneLabelRules& rules);

}  // namespace pcl_terrain::sim
