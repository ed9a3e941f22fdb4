#include <pcl_terrain/sim/sensor_model.h>

#include <cmath>
#include <stdexcept>

namespace pcl_terrain::sim {
namespace {

void require(bool ok, const std::string& sensor, const std::string& what) {
  if (!ok) throw std::invalid_argument("sensor '" + sensor + "': " + what);
}

bool fraction(double v) {
  return v >= 0.0 && v <= 1.0;
}

}  // namespace

void SensorModel::validate() const {
  require(width > 0 && height > 0, name, "width and height must be positive");
  require(size() <= 4'000'000u, name, "more than 4 million pixels");
  if (projection == Projection::Pinhole) {
    require(hfov_deg > 0.0 && hfov_deg < 180.0, name,
            "hfov must be in (0, 180) deg, got " + std::to_string(hfov_deg));
    require(vfov_deg > 0.0 && vfov_deg < 180.0, name,
            "vfov must be in (0, 180) deg, got " + std::to_string(vfov_deg));
  } else {
    require(vfov_top_deg > vfov_bottom_deg && vfov_top_deg < 90.0 && vfov_bottom_deg > -90.0, name,
            "beam elevations must satisfy -90 < bottom < top < 90 deg");
  }
  require(std::isfinite(min_range) && std::isfinite(max_range) && min_range >= 0.0 &&
              max_range > min_range,
          name, "need 0 <= min_range < max_range");
  require(noise_base >= 0.0 && noise_linear >= 0.0 && noise_quadratic >= 0.0, name,
          "noise must not be negative");
  require(fraction(mixed_pixel_probability) && fraction(dropout) && fraction(sunlight), name,
          "probabilities must be in [0, 1]");
  require(min_amplitude >= 0.0 && mixed_pixel_jump > 0.0, name,
          "min_amplitude >= 0 and mixed_pixel_jump > 0");
  require(incidence_cutoff_deg > 0.0 && incidence_cutoff_deg <= 90.0, name,
          "incidence cutoff in (0, 90] deg");
}

std::vector<std::string> sensorNames() {
  return {"sr3000", "stereo_stoc", "lidar64", "usarsim_tof"};
}

SensorModel makeSensor(const std::string& name) {
  SensorModel s;
  s.name = name;
  if (name == "sr3000") {
    // SwissRanger SR-3000 (seed 000 Table 1): ~1 % of range noise, flying pixels at edges,
    // weak returns from dark surfaces far away.
    s.width = 176;
    s.height = 144;
    s.hfov_deg = 47.0;
    s.vfov_deg = 39.0;
    s.min_range = 0.6;
    s.max_range = 7.5;
    s.noise_base = 0.004;
    s.noise_linear = 0.006;
    s.mixed_pixel_probability = 0.6;
    s.mixed_pixel_jump = 0.15;
    s.min_amplitude = 0.004;
    s.dropout = 0.002;
  } else if (name == "stereo_stoc") {
    // Videre STOC (seed 000 Table 1): 9 cm baseline, sigma_z = z^2 * sigma_disp / (f * B) ~ 0.004
    // z^2; texture-less surfaces give no disparity.
    s.width = 640;
    s.height = 480;
    s.hfov_deg = 65.5;
    s.vfov_deg = 51.5;
    s.min_range = 0.686;
    s.max_range = 30.0;
    s.range_is_depth = true;
    s.noise_base = 0.002;
    s.noise_quadratic = 0.004;
    s.needs_texture = true;
    s.dropout = 0.02;
  } else if (name == "lidar64") {
    // HDL-64E-like: 64 beams from +2 to -24.8 deg, 0.2 deg azimuth steps (1800 columns).
    s.projection = Projection::Spinning;
    s.width = 1800;
    s.height = 64;
    s.vfov_top_deg = 2.0;
    s.vfov_bottom_deg = -24.8;
    s.min_range = 0.9;
    s.max_range = 120.0;
    s.noise_base = 0.02;
    s.dropout = 0.005;
    s.incidence_cutoff_deg = 88.0;
  } else if (name == "usarsim_tof") {
    // The small clouds of seed 001 (814-1,724 points): an SR-3000 field of view at about a quarter
    // of its resolution, with simulator-clean ranges; 1,920 pixels, so that the seed's fullest view
    // (terrain B, 1,724 points) fits. With the planetary mount (0.45 m, 2 deg down) a flat floor
    // gives 816 points, the seed's terrain A 814 (docs/SIMULATION_EVAL.md).
    s.width = 48;
    s.height = 40;
    s.hfov_deg = 47.0;
    s.vfov_deg = 39.0;
    s.min_range = 0.6;
    s.max_range = 7.5;
    s.noise_base = 0.003;
    s.noise_linear = 0.002;
  } else {
    std::string known;
    for (const auto& n : sensorNames()) known += (known.empty() ? "" : ", ") + n;
    throw std::invalid_argument("unknown sensor '" + name + "' (known: " + known + ")");
  }
  return s;
}

}  // namespace pcl_terrain::sim
