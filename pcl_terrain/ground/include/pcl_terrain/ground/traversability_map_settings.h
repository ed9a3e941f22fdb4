#pragma once
/// \file traversability_map_settings.h
/// \brief Every parameter of a TraversabilityMap, with its default, in one place.

#include <string>

namespace pcl_terrain {

/// \brief Settings of a TraversabilityMap (map frame: x, y horizontal, z up, metres).
struct TraversabilityMapSettings {
  double resolution = 0.2;  ///< \brief side of a square cell [m]
  /// \brief true: a square window of side window_size that rolls with the robot (a ring buffer:
  /// cells leaving it are forgotten); false: the fixed extent min_x .. max_y.
  bool rolling = false;
  double window_size = 100.0;  ///< \brief side of the rolling window [m]
  double min_x = -50.0;        ///< \brief fixed extent, map frame [m]
  double min_y = -50.0;        ///< \brief fixed extent, map frame [m]
  double max_x = 50.0;         ///< \brief fixed extent, map frame [m]
  double max_y = 50.0;         ///< \brief fixed extent, map frame [m]

  /// \brief Points nearer to the sensor are ignored (the vehicle itself) [m].
  double min_range = 2.0;
  /// \brief Points farther from the sensor are ignored (sparse, noisy) [m].
  double max_range = 60.0;
  /// \brief Height noise of one point: sigma^2(r) = noise_base^2 + (noise_angle * r)^2, range
  /// noise at grazing incidence plus the beam's angular error lifted by the range r [m].
  double noise_base = 0.03;
  /// \brief Angular part of the height noise (beam divergence, calibration) [rad].
  double noise_angle = 0.002;
  /// \brief Lower bound of a cell's variance, so that the map keeps following slow changes and one
  /// scan's many points do not freeze a cell [m^2].
  double min_variance = 1e-4;

  /// \brief A non-ground point counts as an obstacle hit from this height above the ground [m].
  double obstacle_height = 0.25;
  /// \brief Points higher above the ground than this are overhangs (roofs, branches) the robot
  /// passes under: ignored for obstacles [m].
  double clearance = 2.5;
  /// \brief Non-ground points a cell needs in one scan to count as an obstacle hit [count].
  int min_obstacle_points = 2;
  double hit_log_odds = 0.85;   ///< \brief log-odds added by a scan that hits an obstacle
  double free_log_odds = -0.6;  ///< \brief log-odds added by a scan that sees free ground there
  double min_log_odds = -2.0;   ///< \brief clamp, so a cell becomes an obstacle again quickly
  double max_log_odds = 3.5;    ///< \brief clamp, so a moved object decays in a few scans

  /// \brief The robot's footprint around the pose (x along its heading) [m]; cells under it along
  /// the path are drivable (Driven layer, obstacle evidence cleared).
  double footprint_length = 4.0;
  double footprint_width = 2.0;  ///< \brief the footprint's width [m]

  /// \brief Cost 1 (lethal) from this slope; ground above ramp_slope is a ramp [deg].
  double max_slope = 20.0;
  double ramp_slope = 8.0;  ///< \brief inclination from which ground is a ramp [deg]
  double max_step = 0.2;    ///< \brief cost 1 from this step to a neighbour; class Step above [m]
  double max_roughness = 0.1;  ///< \brief cost 1 from this roughness [m]

  /// \brief Throws std::invalid_argument naming the first impossible field.
  void validate() const;
};

}  // namespace pcl_terrain
