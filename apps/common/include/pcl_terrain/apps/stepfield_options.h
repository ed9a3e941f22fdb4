#pragma once
// The block-extraction options (levelling, range-image clean-up, heightfield, grid, blocks) that
// pcl_terrain_stepfield and pcl_terrain_map share, so both tools spell and check them the same way.
#include <pcl_terrain/stepfield/block_terrain_extractor.h>

#include <CLI/CLI.hpp>

#include <cmath>
#include <string>
#include <vector>

namespace pcl_terrain::apps {

/// The options as typed (degrees, text lists), before conversion into BlockExtractionSettings.
struct BlockExtractionOptions {
  BlockExtractionSettings settings;      // fields bound directly where the units already agree
  double pitch_deg = settings.pitch * 180.0 / M_PI;            // [deg], positive looking down
  double roll_deg = settings.roll * 180.0 / M_PI;              // [deg]
  double theta_step_deg = settings.theta_step * 180.0 / M_PI;  // [deg]
  bool no_preprocess = false;
  std::vector<std::string> mask_texts;   // COL,ROW,WIDTH,HEIGHT [px]
};

/// Registers --sensor-height, --sensor-pitch, --sensor-roll, --sensor-forward, --no-preprocess,
/// --mask, --smoothing, --heightfield-cell, --grid-cell, --theta-step, --edge-threshold,
/// --max-grids, --min-block-support and --max-spread on `app`, bound to `options`.
void addBlockExtractionOptions(CLI::App& app, BlockExtractionOptions& options);

/// Converts units and checks every value; throws std::invalid_argument naming the option.
BlockExtractionSettings toBlockExtractionSettings(const BlockExtractionOptions& options);

/// "a,b,c" -> numbers; throws std::invalid_argument naming `option` for an empty list, a
/// non-number or a non-finite value.
std::vector<double> parseNumberList(const std::string& text, const std::string& option);

}  // namespace pcl_terrain::apps
