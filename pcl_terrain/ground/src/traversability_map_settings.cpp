#include "pcl_terrain/ground/traversability_map_settings.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace pcl_terrain {

namespace {
void require(bool ok, const std::string& message) {
  if (!ok) throw std::invalid_argument("TraversabilityMapSettings: " + message);
}
bool positive(double v) {
  return std::isfinite(v) && v > 0.0;
}
}  // namespace

void TraversabilityMapSettings::validate() const {
  require(positive(resolution) && resolution >= 0.01 && resolution <= 100.0,
          "resolution must be in [0.01, 100] m");
  // A cap on the cells keeps a typo (a 1 cm map of a city) from allocating gigabytes.
  constexpr double kMaxCells = 64.0 * 1024 * 1024;
  if (rolling) {
    require(positive(window_size) && window_size >= 2.0 * resolution,
            "window_size must be finite and at least two cells");
    require(std::pow(window_size / resolution, 2) <= kMaxCells,
            "window_size / resolution gives more than 64 Mi cells");
  } else {
    for (double v : {min_x, min_y, max_x, max_y})
      require(std::isfinite(v) && std::abs(v) <= 1e8, "min_x, min_y, max_x, max_y must be finite");
    require(max_x > min_x, "max_x must be above min_x");
    require(max_y > min_y, "max_y must be above min_y");
    require((max_x - min_x) / resolution * ((max_y - min_y) / resolution) <= kMaxCells,
            "the extent / resolution gives more than 64 Mi cells");
  }
  require(std::isfinite(min_range) && min_range >= 0.0, "min_range must be >= 0 m");
  require(std::isfinite(max_range) && max_range > min_range, "max_range must be above min_range");
  require(positive(noise_base), "noise_base must be > 0 m");
  require(std::isfinite(noise_angle) && noise_angle >= 0.0, "noise_angle must be >= 0 rad");
  require(positive(min_variance), "min_variance must be > 0 m^2");
  require(std::isfinite(obstacle_height) && obstacle_height >= 0.0,
          "obstacle_height must be >= 0 m");
  require(std::isfinite(clearance) && clearance > obstacle_height,
          "clearance must be above obstacle_height");
  require(min_obstacle_points >= 1, "min_obstacle_points must be at least 1");
  require(positive(hit_log_odds), "hit_log_odds must be > 0");
  require(std::isfinite(free_log_odds) && free_log_odds < 0.0, "free_log_odds must be < 0");
  require(std::isfinite(min_log_odds) && min_log_odds < 0.0, "min_log_odds must be < 0");
  require(std::isfinite(max_log_odds) && max_log_odds > 0.0, "max_log_odds must be > 0");
  require(std::isfinite(footprint_length) && footprint_length >= 0.0,
          "footprint_length must be >= 0 m");
  require(std::isfinite(footprint_width) && footprint_width >= 0.0,
          "footprint_width must be >= 0 m");
  require(positive(max_slope) && max_slope < 90.0, "max_slope must be in (0, 90) deg");
  require(std::isfinite(ramp_slope) && ramp_slope >= 0.0 && ramp_slope <= max_slope,
          "ramp_slope must be in [0, max_slope] deg");
  require(positive(max_step), "max_step must be > 0 m");
  require(positive(max_roughness), "max_roughness must be > 0 m");
}

}  // namespace pcl_terrain
