#include "pcl_terrain/hough/decision_thresholds.h"

#include <cmath>
#include <stdexcept>

namespace pcl_terrain {

namespace {
void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}
bool isFraction(double v) {
  return std::isfinite(v) && v >= 0.0 && v <= 1.0;
}
}  // namespace

void DecisionThresholds::validate() const {
  require(isFraction(t_m), "t_m must be in [0, 1]");
  require(isFraction(t_h), "t_h must be in [0, 1]");
  require(isFraction(t_p), "t_p must be in [0, 1]");
  require(t_n >= 1, "t_n must be >= 1");
}

void PassabilityLimits::validate() const {
  require(std::isfinite(max_step) && max_step >= 0.0, "max step must be a finite value >= 0 m");
  require(std::isfinite(max_incline) && max_incline >= 0.0 && max_incline <= deg2rad(90.0),
          "max incline must be in [0, 90] deg");
}

void ObstacleCheck::validate() const {
  require(std::isfinite(look_ahead) && look_ahead > 0.0,
          "obstacle check look-ahead must be a finite value > 0 m");
  require(std::isfinite(min_height) && min_height >= 0.0,
          "obstacle check height must be a finite value >= 0 m");
  require(isFraction(max_share), "obstacle check share must be in [0, 1]");
  require(std::isfinite(max_terrain_rms) && max_terrain_rms >= 0.0,
          "obstacle check terrain rms must be a finite value >= 0 m");
  require(std::isfinite(max_support_incline) && max_support_incline >= 0.0 &&
              max_support_incline <= deg2rad(90.0),
          "obstacle check support incline must be in [0, 90] deg");
}

HoughClassifierSettings HoughClassifierSettings::preset(HoughPreset preset) {
  HoughClassifierSettings p;
  switch (preset) {
    case HoughPreset::Paper:
      break;
    case HoughPreset::Planetary:
      p.thresholds = DecisionThresholds::planetary();
      // Seed 001's clouds hold 800-1,700 points: keep the minimum well below that.
      p.requirements.min_points = 50;
      break;
    case HoughPreset::Extended:
      p.addExtensions();
      break;
  }
  return p;
}

HoughClassifierSettings HoughClassifierSettings::preset(const std::string& name) {
  return preset(fromStringOrThrow<HoughPreset>(name));
}

void HoughClassifierSettings::addExtensions() {
  obstacle_check.enabled = true;
  ramp_from_refined_plane = true;
  // The robot's look-ahead, as the obstacle check's: the ground ahead decides, not a far backdrop.
  max_range = obstacle_check.look_ahead;
  floor_must_lead = true;
  dominant_share = 0.4;
  obstacle_check.max_terrain_rms = 0.03;  // ToF noise at 2-3 m is 2-3 cm: a ramp fits within it
  // Chosen on the train half of the simulated seven datasets (docs/SIMULATION_EVAL.md): rubble
  // pieces stand 0.06-0.25 m high and a railing's lower bar 0.08-0.13 m, under the 0.2 m step
  // limit.
  obstacle_check.min_height = 0.1;
  obstacle_check.max_share = 0.2;
}

HoughSpaceSettings HoughClassifierSettings::effectiveSpace() const {
  HoughSpaceSettings s = space;
  if (!center_floor_bin) return s;
  const double res = s.d_resolution;
  const double bins = std::ceil((s.d_max - s.d_min) / res - 1e-9);
  const double first_edge_below_floor = -mount.sensorHeight() - 0.5 * res;
  // Nearest shift; a tie (the floor exactly on an edge) extends the range downward.
  const double k = std::floor((first_edge_below_floor - s.d_min) / res + 0.5 + 1e-9);
  s.d_min = first_edge_below_floor - k * res;
  s.d_max = s.d_min + bins * res;
  return s;
}

void HoughClassifierSettings::validate() const {
  space.validate();
  thresholds.validate();
  limits.validate();
  mount.validate();
  obstacle_check.validate();
  require(isFraction(dominant_share),
          "dominant share must be in [0, 1] (0: the seed's peak test only)");
  require(std::isfinite(max_range) && max_range >= 0.0,
          "maximum range must be a finite value >= 0 m (0: no limit)");
  require(std::isfinite(ramp_min_incline) && ramp_min_incline >= 0.0 &&
              ramp_min_incline <= deg2rad(90.0),
          "ramp minimum incline must be in [0, 90] deg");
  require(std::isfinite(requirements.min_valid_fraction) &&
              requirements.min_valid_fraction >= 0.0 && requirements.min_valid_fraction <= 1.0,
          "minimum valid fraction must be in [0, 1]");
}

}  // namespace pcl_terrain
