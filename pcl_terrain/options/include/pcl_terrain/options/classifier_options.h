#pragma once
/// \file classifier_options.h
/// \brief The Hough classifier's command-line options, shared by every tool that classifies.

#include <pcl_terrain/options/cli_fwd.h>
#include <pcl_terrain/hough/decision_thresholds.h>

#include <optional>
#include <string>
#include <vector>

namespace pcl_terrain::options {

/// \brief The departures from the seed a user can set one by one, in pcl_terrain_classify and
/// pcl_terrain_eval alike; unset ones keep the preset's value.
struct DepartureOptions {
  std::optional<double> max_range;  ///< \brief voting range [m]; 0: every point votes
  std::optional<double>
      obstacle_share;  ///< \brief obstacle check share [fraction]; setting it turns the check on
  std::optional<double> obstacle_height;  ///< \brief obstacle check: standing-off distance [m]
  /// \brief standing-off points within this rms of one plane are terrain [m]; 0: off
  std::optional<double> terrain_rms;
  std::optional<double>
      dominant_share;  ///< \brief bin_max above this share is one plane [fraction]; 0: off
  std::optional<bool> floor_must_lead;  ///< \brief the floor test needs the floor bin to be bin_max

  /// \brief Whether any of them is set.
  bool any() const;
  /// \brief Writes the set ones into p.
  void applyTo(HoughClassifierSettings& p) const;
};

/// \brief Registers --max-range, --obstacle-share, --obstacle-height, --terrain-rms,
/// --dominant-share and --floor-must-lead on app; every help text starts with help_prefix (e.g.
/// "--run: ").
void addDepartureOptions(CLI::App& app, DepartureOptions& options,
                         const std::string& help_prefix = "");

/// \brief Raw option values as typed (angles in degrees); unset ones keep the preset's value.
struct ClassifierOptions {  // NOLINT: plain option storage, documented by addClassifierOptions'
                            // help
  std::string preset = "paper";
  std::optional<double> angle_resolution_deg, d_min, d_max, d_resolution;
  std::vector<double> rho_x_range, rho_y_range;  // MIN,MAX [deg]
  std::optional<double> t_m, t_h, t_p;
  std::optional<int> t_n;
  std::optional<double> max_step, max_incline_deg;
  std::optional<std::size_t> min_points;
  std::optional<double> min_valid_fraction;
  bool seed_distance_grid = false;
  std::optional<double> look_ahead;     // obstacle check reach [m] (not in the seed)
  std::optional<bool> ramp_from_plane;  // ramp typing (not in the seed)
  DepartureOptions departures;          // the other departures (not in the seed)
};

/// \brief Registers --preset, --angle-resolution, --rho-x-range, ... on app, writing into options
/// (the sensor mount has its own options: mount_options.h).
void addClassifierOptions(CLI::App& app, ClassifierOptions& options);

/// \brief Turns the typed options and the mount into parameters; throws std::invalid_argument with
/// a message naming the option if a value is malformed or impossible.
HoughClassifierSettings toParameters(const ClassifierOptions& options, const SensorMount& mount);

}  // namespace pcl_terrain::options
