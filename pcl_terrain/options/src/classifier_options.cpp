#include "pcl_terrain/options/classifier_options.h"

#include <CLI/CLI.hpp>

#include <cmath>
#include <sstream>
#include <string>
#include <stdexcept>

namespace pcl_terrain::options {

void addClassifierOptions(CLI::App& app, ClassifierOptions& o) {
  const HoughClassifierSettings d;  // the defaults, for the help text
  auto deg = [](double rad) {
    std::ostringstream s;
    s << rad2deg(rad);
    return s.str();
  };
  app.add_option("--preset", o.preset,
                 "Decision-tree constants: paper (seed 000's Algorithm 3: tm 2/3, th 1/3, tn 7, "
                 "tp 1/5), planetary (seed 001: tm 0.667, th 0.15, tn 6, tp 0.125) or extended "
                 "(paper plus the obstacle check and ramps from the refined plane)")
      ->capture_default_str()
      ->check(CLI::IsMember(enumNames<HoughPreset>()));
  app.add_option("--angle-resolution", o.angle_resolution_deg,
                 "Angular bin size of rho_x and rho_y [deg] (seed: 45, 15 or 9; default " +
                     deg(d.space.angular_resolution) + ")");
  app.add_option("--rho-x-range", o.rho_x_range,
                 "rho_x range MIN,MAX [deg], > 0 is ground falling away ahead (default " +
                     deg(d.space.rho_x_min) + "," + deg(d.space.rho_x_max) + ")")
      ->delimiter(',')
      ->expected(2)
      ->allow_extra_args(false);
  app.add_option("--rho-y-range", o.rho_y_range,
                 "rho_y range MIN,MAX [deg] (default " + deg(d.space.rho_y_min) + "," +
                     deg(d.space.rho_y_max) + ")")
      ->delimiter(',')
      ->expected(2)
      ->allow_extra_args(false);
  app.add_option(
      "--d-min", o.d_min,
      "Lower edge of the distance axis [m] (default -1; the floor is at -sensor height)");
  app.add_option("--d-max", o.d_max, "Upper edge of the distance axis [m] (default 2)");
  app.add_option("--d-resolution", o.d_resolution, "Distance bin size [m] (default 0.1)");
  app.add_flag(
      "--seed-distance-grid", o.seed_distance_grid,
      "Keep the distance bins exactly on [d-min, d-max) instead of shifting them by up to half "
      "a bin so that the floor lies at a bin centre");
  app.add_option("--tm", o.t_m,
                 "Peak fraction: bins above tm * max count as peaks (default per preset)");
  app.add_option("--th", o.t_h,
                 "Floor fraction: floor if floor-bin hits > th * points (default per preset)");
  app.add_option("--tn", o.t_n,
                 "A single plane needs fewer than tn peak bins (default per preset)");
  app.add_option("--tp", o.t_p,
                 "Plane fraction: max-bin hits must exceed tp * points (default per preset)");
  app.add_option("--max-step", o.max_step,
                 "Largest passable plateau/canyon step [m] (default 0.2)");
  app.add_option("--max-incline", o.max_incline_deg,
                 "Largest passable ramp inclination [deg] (default 35)");
  app.add_option("--look-ahead", o.look_ahead,
                 "Obstacle check: horizontal reach from the sensor [m] (default " +
                     std::to_string(d.obstacle_check.look_ahead).substr(0, 3) + ")");
  app.add_option("--ramp-from-plane", o.ramp_from_plane,
                 "true/false: a horizontal winning bin whose refined plane is inclined >= 5 deg is "
                 "a ramp (not in the seed; true in the extended preset)");
  addDepartureOptions(app, o.departures);
  app.add_option("--min-points", o.min_points,
                 "Fewest finite points to classify, else insufficient_data (default " +
                     std::to_string(d.requirements.min_points) + ")");
  app.add_option("--min-valid-fraction", o.min_valid_fraction,
                 "Organised clouds: fewest finite pixels as a fraction, else insufficient_data "
                 "(default 0.05)");
}

bool DepartureOptions::any() const {
  return max_range || obstacle_share || obstacle_height || terrain_rms || dominant_share ||
         floor_must_lead;
}

void DepartureOptions::applyTo(HoughClassifierSettings& p) const {
  if (max_range) p.max_range = *max_range;
  if (obstacle_share) {
    p.obstacle_check.enabled = true;
    p.obstacle_check.max_share = *obstacle_share;
  }
  if (obstacle_height) p.obstacle_check.min_height = *obstacle_height;
  if (terrain_rms) p.obstacle_check.max_terrain_rms = *terrain_rms;
  if (dominant_share) p.dominant_share = *dominant_share;
  if (floor_must_lead) p.floor_must_lead = *floor_must_lead;
}

void addDepartureOptions(CLI::App& app, DepartureOptions& o, const std::string& prefix) {
  // Help values read from the presets, so the text cannot drift from what the presets do.
  const HoughClassifierSettings d;
  const HoughClassifierSettings e = HoughClassifierSettings::preset("extended");
  auto num = [](double v) {
    std::ostringstream s;
    s << v;
    return s.str();
  };
  const std::string in_extended = " in the extended preset)";
  app.add_option(
      "--obstacle-share", o.obstacle_share,
      prefix +
          "Obstacle check (not in the seed; turns it on): obstacle if more than this share of the "
          "points within the look-ahead stand off both the floor and the winning plane (" +
          num(e.obstacle_check.max_share) + in_extended);
  app.add_option(
      "--obstacle-height", o.obstacle_height,
      prefix +
          "Obstacle check: a point farther than this from both planes stands off [m] (default " +
          num(d.obstacle_check.min_height) + ", " + num(e.obstacle_check.min_height) + in_extended);
  app.add_option(
      "--terrain-rms", o.terrain_rms,
      prefix +
          "Obstacle check: standing-off points within this rms of one drivable plane are terrain, "
          "not an obstacle [m] (0: off; " +
          num(e.obstacle_check.max_terrain_rms) + in_extended);
  app.add_option(
      "--max-range", o.max_range,
      prefix +
          "Only points within this horizontal distance of the sensor vote [m] (not in the seed; 0: "
          "all; " +
          num(e.max_range) + in_extended);
  app.add_option("--dominant-share", o.dominant_share,
                 prefix +
                     "bin_max holding more than this share is one plane whatever t_n (not in the "
                     "seed; 0: off; " +
                     num(e.dominant_share) + in_extended);
  app.add_option(
      "--floor-must-lead", o.floor_must_lead,
      prefix + "true/false: the floor test needs the floor bin to be bin_max (not in the seed; " +
          (e.floor_must_lead ? "true" : "false") + in_extended);
}

HoughClassifierSettings toParameters(const ClassifierOptions& o, const SensorMount& mount) {
  HoughClassifierSettings p = HoughClassifierSettings::preset(o.preset);
  if (o.angle_resolution_deg) p.space.angular_resolution = deg2rad(*o.angle_resolution_deg);
  if (!o.rho_x_range.empty()) {
    p.space.rho_x_min = deg2rad(o.rho_x_range[0]);
    p.space.rho_x_max = deg2rad(o.rho_x_range[1]);
  }
  if (!o.rho_y_range.empty()) {
    p.space.rho_y_min = deg2rad(o.rho_y_range[0]);
    p.space.rho_y_max = deg2rad(o.rho_y_range[1]);
  }
  if (o.d_min) p.space.d_min = *o.d_min;
  if (o.d_max) p.space.d_max = *o.d_max;
  if (o.d_resolution) p.space.d_resolution = *o.d_resolution;
  if (o.t_m) p.thresholds.t_m = *o.t_m;
  if (o.t_h) p.thresholds.t_h = *o.t_h;
  if (o.t_n) p.thresholds.t_n = *o.t_n;
  if (o.t_p) p.thresholds.t_p = *o.t_p;
  if (o.max_step) p.limits.max_step = *o.max_step;
  if (o.max_incline_deg) p.limits.max_incline = deg2rad(*o.max_incline_deg);
  p.mount = mount;
  if (o.min_points) p.requirements.min_points = *o.min_points;
  if (o.min_valid_fraction) p.requirements.min_valid_fraction = *o.min_valid_fraction;
  p.center_floor_bin = !o.seed_distance_grid;
  if (o.look_ahead) p.obstacle_check.look_ahead = *o.look_ahead;
  if (o.ramp_from_plane) p.ramp_from_refined_plane = *o.ramp_from_plane;
  o.departures.applyTo(p);
  p.validate();  // throws std::invalid_argument naming the value
  return p;
}

}  // namespace pcl_terrain::options
