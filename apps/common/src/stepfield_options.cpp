#include <pcl_terrain/apps/stepfield_options.h>
#include <pcl_terrain/common/number_text.h>

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace pcl_terrain::apps {

namespace {
constexpr double kDeg = M_PI / 180.0;
}

std::vector<double> parseNumberList(const std::string& text, const std::string& option) {
  std::vector<double> v;
  std::istringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    const std::optional<double> x = parseFiniteNumber(item);
    if (!x) throw std::invalid_argument(option + ": not a number list: '" + text + "'");
    v.push_back(*x);
  }
  if (v.empty()) throw std::invalid_argument(option + ": empty list");
  return v;
}

void addBlockExtractionOptions(CLI::App& app, BlockExtractionOptions& o) {
  BlockExtractionSettings& s = o.settings;
  // Defaults shown from the bound values (BlockExtractionSettings'), not retyped.
  app.add_option("--sensor-height", s.sensor_height,
                 "Sensor height above the robot's ground [m], added to z after levelling so that heights are above "
                 "the ground (0: the cloud's z = 0 is the ground)")
      ->capture_default_str();
  app.add_option("--sensor-pitch", o.pitch_deg, "Sensor pitch, positive looking down [deg]")->capture_default_str();
  app.add_option("--sensor-roll", o.roll_deg, "Sensor roll [deg]")->capture_default_str();
  app.add_option("--sensor-forward", s.sensor_forward, "Sensor ahead of the robot's reference point [m], added to x")
      ->capture_default_str();
  app.add_flag("--no-preprocess", o.no_preprocess,
               "Organised clouds: skip masking, mixed-pixel removal and smoothing (levelling still applies)");
  app.add_option("--mask", o.mask_texts, "Image rectangle COL,ROW,WIDTH,HEIGHT [px] to drop (the robot body); repeatable")
      ->allow_extra_args(false);
  app.add_option("--smoothing", s.smoothing, "Range smoothing kernel, odd [px]; 1 disables")->capture_default_str();
  app.add_option("--heightfield-cell", s.heightfield_cell, "Heightfield cell [m]")->capture_default_str();
  app.add_option("--grid-cell", s.grid_cell, "Stepfield block size, a whole multiple of the heightfield cell [m]")
      ->capture_default_str();
  app.add_option("--theta-step", o.theta_step_deg, "Radon angle step [deg]")->capture_default_str();
  app.add_option("--edge-threshold", s.edge_threshold, "Smallest height step that makes an edge [m]")
      ->capture_default_str();
  app.add_option("--max-grids", s.max_grids, "Most grid patches to look for")->capture_default_str();
  app.add_option("--min-block-support", s.min_block_support, "Fewest observed heightfield cells per block")
      ->capture_default_str();
  app.add_option("--max-spread", s.max_spread, "Largest height spread inside a block [m]")->capture_default_str();
}

BlockExtractionSettings toBlockExtractionSettings(const BlockExtractionOptions& o) {
  BlockExtractionSettings s = o.settings;
  if (!std::isfinite(o.pitch_deg) || std::abs(o.pitch_deg) >= 90)
    throw std::invalid_argument("--sensor-pitch must be finite and within (-90, 90) deg");
  if (!std::isfinite(o.roll_deg) || std::abs(o.roll_deg) >= 90)
    throw std::invalid_argument("--sensor-roll must be finite and within (-90, 90) deg");
  s.pitch = o.pitch_deg * kDeg;
  s.roll = o.roll_deg * kDeg;
  s.theta_step = o.theta_step_deg * kDeg;
  s.preprocess = !o.no_preprocess;
  for (const std::string& m : o.mask_texts) {
    const std::vector<double> r = parseNumberList(m, "--mask");
    if (r.size() != 4 || r[2] < 0 || r[3] < 0)
      throw std::invalid_argument("--mask: expected COL,ROW,WIDTH,HEIGHT, got '" + m + "'");
    s.masks.push_back({int(r[0]), int(r[1]), int(r[2]), int(r[3])});
  }
  if (!std::isfinite(s.sensor_height)) throw std::invalid_argument("--sensor-height must be finite");
  if (!std::isfinite(s.sensor_forward)) throw std::invalid_argument("--sensor-forward must be finite");
  if (s.smoothing < 1 || s.smoothing % 2 == 0) throw std::invalid_argument("--smoothing must be odd and >= 1");
  if (!(s.heightfield_cell > 0) || !std::isfinite(s.heightfield_cell))
    throw std::invalid_argument("--heightfield-cell must be > 0");
  if (!(s.grid_cell > 0) || !std::isfinite(s.grid_cell)) throw std::invalid_argument("--grid-cell must be > 0");
  const double ratio = s.grid_cell / s.heightfield_cell;
  if (std::abs(ratio - std::round(ratio)) > 1e-6 * ratio)
    throw std::invalid_argument("--grid-cell must be a whole multiple of --heightfield-cell");
  if (!(o.theta_step_deg > 0 && o.theta_step_deg <= 90)) throw std::invalid_argument("--theta-step must be in (0, 90]");
  if (!(s.edge_threshold >= 0)) throw std::invalid_argument("--edge-threshold must be >= 0");
  if (s.max_grids < 1) throw std::invalid_argument("--max-grids must be >= 1");
  if (!(s.max_spread >= 0)) throw std::invalid_argument("--max-spread must be >= 0");
  return s;
}

}  // namespace pcl_terrain::apps
