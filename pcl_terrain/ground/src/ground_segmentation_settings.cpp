#include "pcl_terrain/ground/ground_segmentation_settings.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace pcl_terrain {

namespace {
void require(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument(message);
}
bool finite(double v) {
  return std::isfinite(v);
}
// The angle grid of a Hough space (vote., seed.): a step in (0, 45] deg, a range in [0, 45] deg and
// at most max_steps steps each side, so that a vote visits at most (2 max_steps + 1)^2 angle pairs.
void requireAngleGrid(const std::string& prefix, double step, double range, int max_steps) {
  require(finite(step) && step > 0.0 && step <= deg2rad(45.0),
          prefix + "angle_step must be in (0, 45] deg");
  require(finite(range) && range >= 0.0 && range <= deg2rad(45.0),
          prefix + "angle_range must be in [0, 45] deg");
  const int pairs = (2 * max_steps + 1) * (2 * max_steps + 1);
  require(range / step <= max_steps, prefix + "angle_range / " + prefix +
                                         "angle_step must be at most " + std::to_string(max_steps) +
                                         " (" + std::to_string(pairs) + " angle pairs)");
}
}  // namespace

void GroundZoneSettings::validate() const {
  require(finite(min_range) && min_range >= 0.0, "zones.min_range must be a finite value >= 0 m");
  require(finite(max_range) && max_range > min_range && max_range <= 1e5,
          "zones.max_range must be finite, above min_range and at most 1e5 m");
  require(finite(cell_size) && cell_size >= 0.05 && cell_size <= max_range,
          "zones.cell_size must be in [0.05 m, max_range]");
  require(finite(growth) && growth >= 0.0 && growth <= 1.0, "zones.growth must be in [0, 1]");
  require(finite(points_per_cell) && points_per_cell >= 3.0,
          "zones.points_per_cell must be at least 3");
  require(min_sectors >= 1 && max_sectors >= min_sectors && max_sectors <= 4096,
          "zones.min_sectors/max_sectors must satisfy 1 <= min <= max <= 4096");
  // A cell index is 32 bits and the ring table must stay small.
  require((max_range - min_range) / cell_size <= 100000,
          "zones.cell_size is too small for max_range (over 1e5 rings)");
}

void GroundCellVoteSettings::validate() const {
  requireAngleGrid("vote.", angle_step, angle_range, 8);
  require(finite(bin_size) && bin_size >= 0.01 && bin_size <= 1.0,
          "vote.bin_size must be in [0.01, 1] m");
  require(finite(below) && below >= bin_size && below < 22 * bin_size,
          "vote.below must be in [bin_size, 22 x bin_size) (the window holds 24 bins)");
}

void GroundSeedSettings::validate() const {
  require(finite(range) && range > 0.0, "seed.range must be a finite value > 0 m");
  requireAngleGrid("seed.", angle_step, angle_range, 12);
  require(finite(min_tilt) && min_tilt >= 0.0 && min_tilt < deg2rad(45.0),
          "seed.min_tilt must be in [0, 45) deg");
  require(finite(height_window) && height_window >= 0.2 && height_window <= 12.8,
          "seed.height_window must be in [0.2, 12.8] m");
  require(finite(max_height) && max_height > 0.0 && max_height <= 1e4,
          "seed.max_height must be in (0, 1e4] m");
}

void GroundDecisionSettings::validate() const {
  require(min_points >= 1, "decision.min_points must be at least 1");
  require(min_support >= 3, "decision.min_support must be at least 3 (a plane)");
  require(finite(support_share) && support_share >= 0.0 && support_share <= 1.0,
          "decision.support_share must be in [0, 1]");
  require(finite(reanchor_share) && reanchor_share >= 0.0 && reanchor_share <= 1.0,
          "decision.reanchor_share must be in [0, 1]");
  for (const auto& [value, name] : {std::pair{above, "above"},
                                    {max_rise, "max_rise"},
                                    {max_roughness, "max_roughness"},
                                    {band_above, "band_above"},
                                    {band_below, "band_below"},
                                    {fit_band, "fit_band"},
                                    {step_min, "step_min"},
                                    {max_jump, "max_jump"},
                                    {island_step, "island_step"},
                                    {obstacle_height, "obstacle_height"},
                                    {clearance, "clearance"},
                                    {column_height, "column_height"},
                                    {column_extent, "column_extent"},
                                    {column_layer, "column_layer"},
                                    {wall_rms, "wall_rms"},
                                    {wall_band, "wall_band"}})
    require(finite(value) && value >= 0.0,
            std::string("decision.") + name + " must be a finite value >= 0 m");
  require(fit_band > 0.0, "decision.fit_band must be > 0 m");
  require(finite(column_size) && column_size >= 0.01,
          "decision.column_size must be a finite value >= 0.01 m");
  require(clearance > obstacle_height, "decision.clearance must be above decision.obstacle_height");
  require(finite(ramp_min_incline) && ramp_min_incline >= 0.0 && ramp_min_incline < deg2rad(90.0),
          "decision.ramp_min_incline must be in [0, 90) deg");
  limits.validate();
}

void GroundSurfaceSettings::validate() const {
  require(passes >= 0 && passes <= 8, "surface.passes must be in [0, 8]");
  require(finite(cell_size) && cell_size >= 0.1 && cell_size <= 1000.0,
          "surface.cell_size must be in [0.1, 1000] m");
  require(finite(above) && above >= 0.0, "surface.above must be a finite value >= 0 m");
  require(!std::isnan(below) && below >= 0.0, "surface.below must be >= 0 m (or infinity)");
}

void GroundMorphologySettings::validate() const {
  require(finite(max_window) && max_window >= 0.0 && max_window <= 1000.0,
          "morphology.max_window must be in [0, 1000] m");
  require(finite(cell_size) && cell_size >= 0.1 && cell_size <= 100.0,
          "morphology.cell_size must be in [0.1, 100] m");
  require(finite(window_step) && window_step > 0.0,
          "morphology.window_step must be a finite value > 0 m");
  // At most 1000 openings (each one a sweep over the grid).
  require(max_window / std::max(window_step, cell_size) <= 1000.0,
          "morphology.max_window / window_step must be at most 1000 (openings)");
  for (const auto& [value, name] : {std::pair{slope, "slope"},
                                    {threshold, "threshold"},
                                    {ground_threshold, "ground_threshold"},
                                    {scalar, "scalar"}})
    require(finite(value) && value >= 0.0,
            std::string("morphology.") + name + " must be a finite value >= 0");
  require(!std::isnan(below) && below >= 0.0, "morphology.below must be >= 0 m (or infinity)");
}

void GroundSegmentationSettings::validate() const {
  mount.validate();
  zones.validate();
  vote.validate();
  seed.validate();
  decision.validate();
  surface.validate();
  morphology.validate();
  require(decision.above + vote.below < 22 * vote.bin_size,
          "decision.above + vote.below must fit in the 24 height bins of the cell space");
}

GroundSegmentationSettings GroundSegmentationSettings::preset(const std::string& name) {
  return preset(fromStringOrThrow<GroundPreset>(name));
}

GroundSegmentationSettings GroundSegmentationSettings::preset(GroundPreset preset) {
  GroundSegmentationSettings s;
  switch (preset) {
    case GroundPreset::Lidar:
      return s;
    case GroundPreset::Survey: {
      // Airborne and mapping clouds are levelled and have no vehicle; the "sensor" is the
      // re-centred cloud's centre, so the height is searched for and the rings start at it. About 1
      // point per m^2: cells of 5 m hold tens of points at every range, and buildings are larger
      // than the seed's reach.
      s.seed.estimate_attitude = false;
      s.seed.estimate_height = true;
      s.seed.range = 40.0;
      s.zones.min_range = 0.0;
      s.zones.max_range = 1000.0;
      s.zones.cell_size = 5.0;
      s.zones.growth = 0.0;
      s.zones.max_sectors = 1024;
      s.zones.fit_to_cloud = true;
      s.zones.points_per_cell = 25.0;
      // Terrain, not roads: cells of 10-20 m on hills change slope and height by metres from one to
      // the next, and airborne heights are noisier (decimetres), so the cell space is steeper and
      // taller, the bands wider. Chosen on the ISPRS chosen-on half only (samples 11 21 23 31 42 52
      // 54 71; coordinate descent over these and the surface settings below, issue 31) and reported
      // on the check half (12 22 24 41 51 53 61) in docs/GROUND.md; before, they were chosen on all
      // 15.
      s.vote.angle_range = deg2rad(24.0);
      s.vote.angle_step = deg2rad(6.0);
      s.vote.bin_size = 0.4;
      s.vote.below = 3.0;
      s.decision.above = 5.0;
      s.decision.max_rise = 3.0;
      s.decision.band_above = 2.0;
      s.decision.fit_band = 0.3;
      s.decision.max_roughness = 1.0;
      // Nothing stands below the ground in an airborne cloud (low outliers are rare): a point as
      // far below its cell's plane as the cell space searches is ground, where the plane of a 5-20
      // m cell on a slope rides above its lowest points.
      s.decision.band_below = s.vote.below;
      // Terrain cells of 5-20 m step by metres on hills, so a roof is told by a larger step all
      // round. Chosen on eight of the ISPRS samples and checked on the other seven
      // (docs/GROUND.md).
      s.decision.island_step = 3.0;
      // No wall feet or bush columns to cut: from above, walls are not seen and trees stand over
      // ground.
      s.decision.column_height = 0.0;
      s.decision.wall_rms = 0.0;
      // Hillsides bend within a 5-20 m cell and its plane leaves their points off the band (type I
      // errors on samp52/53): the height grid of the labelled ground follows them. Chosen on the
      // same eight samples, checked on the other seven (docs/GROUND.md).
      s.surface.passes = 2;
      s.surface.cell_size = 5.0;
      s.surface.above = 0.5;
      s.surface.below = std::numeric_limits<double>::infinity();  // nothing stands under the ground
      // Then the morphological surface (step 7): the cells' 2 m band and the height grid still take
      // low vegetation and low roofs as ground (type II 5-16 %) and lose the ground of refused
      // cells on steep broken terrain (type I 15 % on samp11/53); the opened minimum surface
      // follows the terrain under both. Pingel et al.'s defaults but for the slope (0.15 -> 0.2)
      // and scalar (1.25 -> 1); the cells' labels pick the threshold (0.7 m for their ground, 0.3 m
      // for the rest), and nothing is cut below the surface. Chosen on the ISPRS chosen-on half
      // only (coordinate descent, docs/GROUND.md; with it the height grid's `above` 0.8 -> 0.5 m
      // and its passes 3 -> 2, which also pays for part of the step's time).
      s.morphology.max_window = 18.0;
      s.morphology.cell_size = 1.0;
      s.morphology.window_step = 1.0;
      s.morphology.slope = 0.2;
      s.morphology.threshold = 0.3;
      s.morphology.ground_threshold = 0.7;
      s.morphology.scalar = 1.0;
      s.morphology.below = std::numeric_limits<double>::infinity();
      return s;
    }
    case GroundPreset::Indoor: {
      // Room scans and RGB-D frames: the floor within a few metres, dense, the height not known.
      s.seed.estimate_height = true;
      s.seed.range = 6.0;
      s.zones.min_range = 0.2;
      s.zones.max_range = 20.0;
      s.zones.cell_size = 0.5;
      s.zones.growth = 0.05;
      return s;
    }
  }
  return s;
}

}  // namespace pcl_terrain
