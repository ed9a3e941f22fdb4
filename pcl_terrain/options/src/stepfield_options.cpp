#include <pcl_terrain/options/stepfield_options.h>

#include <pcl_terrain/options/keyword_options.h>
#include <pcl_terrain/common/angles.h>

#include <CLI/CLI.hpp>

#include <stdexcept>

namespace pcl_terrain::options {

void addBlockExtractionOptions(CLI::App& app, BlockExtractionOptions& o) {
  BlockExtractionSettings& s = o.settings;
  // Defaults shown from the bound values (BlockExtractionSettings'), not retyped.
  addMountOptions(app, o.mount);
  app.add_flag("--no-preprocess", o.no_preprocess,
               "Organised clouds: skip masking, mixed-pixel removal and smoothing (levelling still "
               "applies)");
  app.add_option("--mask", o.masks,
                 "Image rectangle COL,ROW,WIDTH,HEIGHT [px] to drop (the robot body); repeatable")
      ->delimiter(',')
      ->allow_extra_args(false);
  app.add_option("--smoothing", s.range_image.smoothing,
                 "Range smoothing kernel, odd [px]; 1 disables")
      ->capture_default_str();
  app.add_option("--heightfield-cell", s.heightfield_cell, "Heightfield cell [m]")
      ->capture_default_str();
  app.add_option("--grid-cell", s.grid_cell,
                 "Stepfield block size, a whole multiple of the heightfield cell [m]")
      ->capture_default_str();
  app.add_option("--theta-step", o.theta_step_deg, "Radon angle step [deg]")->capture_default_str();
  app.add_option("--edge-threshold", s.edge_threshold,
                 "Smallest height step that makes an edge [m]")
      ->capture_default_str();
  app.add_option("--max-grids", s.max_grids, "Most grid patches to look for")
      ->capture_default_str();
  app.add_option("--min-block-support", s.min_block_support,
                 "Fewest observed heightfield cells per block")
      ->capture_default_str();
  app.add_option("--max-spread", s.max_spread, "Largest height spread inside a block [m]")
      ->capture_default_str();
}

BlockExtractionSettings toBlockExtractionSettings(const BlockExtractionOptions& o) {
  BlockExtractionSettings s = o.settings;
  s.mount = o.mount.toMount();
  s.input_frame = o.mount.frame();
  s.theta_step = deg2rad(o.theta_step_deg);
  s.preprocess = !o.no_preprocess;
  for (const auto& m : o.masks) s.range_image.masks.push_back({m[0], m[1], m[2], m[3]});
  s.validate();  // the library's one check; its message names the setting
  return s;
}

BlockExtractionSettings blockExtractionSettingsFromKeywords(
    const std::vector<std::pair<std::string, std::string>>& keywords) {
  CLI::App app("options");
  BlockExtractionOptions options;
  addBlockExtractionOptions(app, options);
  parseKeywords(app, keywords);
  return toBlockExtractionSettings(options);
}

void addLevelsOption(CLI::App& app, std::vector<double>& levels, const std::string& purpose) {
  app.add_option("--levels", levels, "Block height levels L1,L2,... [m]: " + purpose)
      ->delimiter(',')
      ->allow_extra_args(false)
      ->capture_default_str();
}

HeightLevels toHeightLevels(const std::vector<double>& levels) {
  try {
    return HeightLevels(levels);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("--levels: ") + e.what());
  }
}

StepfieldSettings stepfieldSettingsFromKeywords(
    const std::vector<std::pair<std::string, std::string>>& keywords) {
  CLI::App app("options");
  BlockExtractionOptions options;
  std::vector<double> levels = HeightLevels().levels();
  addBlockExtractionOptions(app, options);
  addLevelsOption(app, levels, "the blocks' level_m");
  parseKeywords(app, keywords);
  return {toBlockExtractionSettings(options), toHeightLevels(levels)};
}

}  // namespace pcl_terrain::options
