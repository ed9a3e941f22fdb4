#pragma once
/// \file decision_thresholds.h
/// \brief The constants of the decision tree (seed 000, Algorithm 3) and of passability.

#include <pcl_terrain/common/enum_names.h>
#include <pcl_terrain/common/sensor_mount.h>
#include <pcl_terrain/hough/hough_space_settings.h>

#include <string>

namespace pcl_terrain {

/// \brief Thresholds of Algorithm 3. Fractions are of the number of points voted (#PC).
struct DecisionThresholds {
  /// \brief a bin is a "peak" if it has more than t_m * hits(bin_max) [fraction]
  double t_m = 2.0 / 3.0;
  double t_h = 1.0 / 3.0;  ///< \brief floor if hits(floor bin) > t_h * #PC [fraction]
  int t_n = 7;             ///< \brief a single plane needs fewer than t_n peak bins [count]
  double t_p = 1.0 / 5.0;  ///< \brief ... and hits(bin_max) > t_p * #PC [fraction]

  /// \brief The seed's indoor/outdoor constants: 2/3, 1/3, 7, 1/5 (seed 000, section 2.4).
  static DecisionThresholds paper() { return {}; }
  /// \brief The planetary constants of seed 001: 0.667, 0.15, 6, 0.125.
  static DecisionThresholds planetary() { return {0.667, 0.15, 6, 0.125}; }
  /// \brief Throws std::invalid_argument if a fraction is outside [0, 1] or t_n < 1.
  void validate() const;
};

/// \brief What the robot can drive: Rugbot limits by default (seed 000, section 2.3.1).
struct PassabilityLimits {
  double max_step = 0.2;               ///< \brief largest passable plateau/canyon step [m]
  double max_incline = deg2rad(35.0);  ///< \brief largest passable combined ramp inclination [rad]
  /// \brief Throws std::invalid_argument if a limit is negative or not finite.
  void validate() const;
};

/// \brief Minimum meaningful data before a class is assigned (seed 000, table 3 "excluded").
struct DataRequirements {
  /// \brief fewest finite points inside the region of interest [count]
  std::size_t min_points = 100;
  double min_valid_fraction = 0.05;  ///< \brief organised clouds: fewest finite pixels [fraction]
};

/// \brief Not in the seed: a check after Algorithm 3 for obstacles standing on the ground.
///
/// Algorithm 3 stops at "floor" as soon as the robot's floor bin holds more than t_h of the points,
/// even when a bush, tree or wall fills the rest of the view; seed 000's human labels call such
/// scenes obstacles. The check counts, among the points within look_ahead of the sensor, those
/// more than min_height above both supporting planes (the robot's floor and the winning refined
/// plane) or more than min_height below both: things the robot could not drive over or into. Points
/// between the two planes (the top beyond a ramp, a curb face) are terrain. More than max_share of
/// them turns any class into obstacle.
struct ObstacleCheck {
  /// \brief run the check (off in the seed's presets "paper" and "planetary")
  bool enabled = false;
  /// \brief only points within this horizontal distance of the sensor count [m]
  double look_ahead = 4.0;
  /// \brief a point stands off a plane if farther from it than this (the step limit) [m]
  double min_height = 0.2;
  /// \brief obstacle if more than this share of the look-ahead points stand off [fraction]
  double max_share = 0.25;
  /// \brief a winning plane steeper than this (a wall) is no support: only the floor is [rad]
  double max_support_incline = deg2rad(45.0);
  /// \brief The standing-off points are terrain, not an obstacle, if they fit one plane within this
  /// rms distance and no steeper than the passable incline: the ramp or curb top beyond a floor
  /// that won the tree (at 45 deg the space has no ramp bin); 0 turns this off [m].
  double max_terrain_rms = 0.0;
  /// \brief Throws std::invalid_argument if a value is negative, not finite or the share is outside
  /// [0, 1].
  void validate() const;
};

/// \brief The classifier's named settings: Paper (seed 000's Algorithm 3 exactly), Planetary (seed
/// 001's constants), Extended (the paper's constants plus every departure: obstacle check, ramps
/// from the refined plane, 4 m range, floor must lead, dominant share 0.4).
enum class HoughPreset { Paper, Planetary, Extended };

/// \brief The preset names of --preset, the eval tables and the Python keywords.
constexpr auto enumNameTable(HoughPreset) {
  return makeEnumNames<HoughPreset>("preset", "?", {"paper", "planetary", "extended"});
}

/// \brief Every setting of the Hough classifier.
struct HoughClassifierSettings {
  HoughSpaceSettings space;       ///< \brief discretisation of the Hough space
  DecisionThresholds thresholds;  ///< \brief Algorithm 3 constants
  PassabilityLimits limits;       ///< \brief what is passable
  SensorMount mount;  ///< \brief where the sensor sits on the robot (common/sensor_mount.h)
  DataRequirements requirements;  ///< \brief when to report insufficient data
  /// \brief Shift the distance grid by less than half a bin so that the floor (d = -height) lies at
  /// a bin centre. The seed's fixed grid puts a floor that falls on a bin edge (a sensor 0.5 m up
  /// with the default [-1, 2) m at 0.1 m) half into each of two bins, which halves its hits and
  /// breaks the floor and peakedness tests; centring also centres every plateau and canyon whose
  /// step is a multiple of the resolution. false gives the seed's grid exactly.
  bool center_floor_bin = true;
  /// \brief Not in the seed: the obstacle check after Algorithm 3 (see ObstacleCheck).
  ObstacleCheck obstacle_check;
  /// \brief Not in the seed: a horizontal decisive bin whose refined plane is inclined by at least
  /// ramp_min_incline is a ramp. At 45 deg the space has no sample between 0 and -45 deg, so a 20
  /// deg ramp wins a horizontal bin, whose refined plane is the ramp itself; the seed then calls it
  /// floor or (its extension under the robot lying below the floor) canyon. false: the seed's
  /// typing by bin.
  bool ramp_from_refined_plane = false;
  /// \brief Smallest refined inclination typed as ramp when ramp_from_refined_plane [rad].
  double ramp_min_incline = deg2rad(5.0);
  /// \brief Not in the seed: only points within this horizontal distance of the sensor vote and
  /// count in #PC; 0 keeps every point (the seed) [m]. The question is the ground ahead: a far
  /// backdrop or a building 10 m away otherwise dilutes the bush in front of the robot.
  double max_range = 0.0;
  /// \brief Not in the seed: the floor test needs the floor bin to be bin_max as well (hits(floor)
  /// >= hits(bin_max)). With the sensor pitched down the robot's floor holds a third of a frame
  /// whose larger part is a ramp or a plateau ahead; the seed then says floor, this says
  /// type(bin_max).
  bool floor_must_lead = false;
  /// \brief Not in the seed: bin_max holding more than this share of #PC is a single plane whatever
  /// the number of peak bins (t_n); 0 is the seed's test [fraction]. At 9 deg a curved or rough
  /// ramp spreads over more than t_n = 7 neighbouring bins although one bin holds half the points.
  double dominant_share = 0.0;

  /// \brief The Hough space actually used: space, shifted if center_floor_bin.
  HoughSpaceSettings effectiveSpace() const;

  /// \brief The settings of a preset (HoughPreset).
  static HoughClassifierSettings preset(HoughPreset preset);
  /// \brief The settings of a preset by name ("paper", "planetary", "extended"); throws
  /// std::invalid_argument "unknown preset 'NAME' (paper, planetary, extended)" otherwise.
  static HoughClassifierSettings preset(const std::string& name);
  /// \brief Turns on the departures of the "extended" preset (the obstacle check with its height,
  /// share and terrain rms, ramps from the refined plane, range = the check's look-ahead, floor
  /// must lead, dominant share 0.4) and keeps everything else (thresholds, mount, space):
  /// preset("extended") is preset("paper") with these, and any preset can take them.
  void addExtensions();
  /// \brief Validates every part; throws std::invalid_argument naming the bad value.
  void validate() const;
};

}  // namespace pcl_terrain
