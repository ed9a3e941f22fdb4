#pragma once
/// \file stepfield_options.h
/// \brief The block-extraction options (mount, range-image clean-up, heightfield, grid, blocks)
/// that pcl_terrain_stepfield and pcl_terrain_map share, so both tools spell and check them the
/// same way.

#include <pcl_terrain/options/cli_fwd.h>
#include <pcl_terrain/options/mount_options.h>
#include <pcl_terrain/stepfield/block_terrain_extractor.h>
#include <pcl_terrain/stepfield/height_levels.h>

#include <array>
#include <string>
#include <utility>
#include <vector>

namespace pcl_terrain::options {

/// \brief The options as typed (degrees), before conversion into BlockExtractionSettings.
struct BlockExtractionOptions {
  BlockExtractionSettings settings;  ///< \brief fields bound directly where the units already agree
  MountOptions mount;                ///< \brief --sensor-* [m, deg]
  /// \brief --theta-step [deg]
  double theta_step_deg = rad2deg(BlockExtractionSettings().theta_step);
  bool no_preprocess = false;             ///< \brief --no-preprocess
  std::vector<std::array<int, 4>> masks;  ///< \brief --mask COL,ROW,WIDTH,HEIGHT [px], repeatable
};

/// \brief Registers the mount options, --no-preprocess, --mask, --smoothing, --heightfield-cell,
/// --grid-cell, --theta-step, --edge-threshold, --max-grids, --min-block-support and --max-spread.
void addBlockExtractionOptions(CLI::App& app, BlockExtractionOptions& options);

/// \brief Converts units and validates with BlockExtractionSettings::validate(); throws
/// std::invalid_argument with its message.
BlockExtractionSettings toBlockExtractionSettings(const BlockExtractionOptions& options);

/// \brief The settings from (option name, value) pairs (keyword_options.h), as
/// pcl_terrain_stepfield takes them; throws std::invalid_argument with the tool's message.
BlockExtractionSettings blockExtractionSettingsFromKeywords(
    const std::vector<std::pair<std::string, std::string>>& keywords);

/// \brief Registers --levels L1,L2,... [m] (default the seed's 0.05,0.1,0.2,0.3,0.4) on app;
/// `purpose` ends its help ("the blocks' level_m", "the map files").
void addLevelsOption(CLI::App& app, std::vector<double>& levels, const std::string& purpose);

/// \brief The levels as HeightLevels; throws std::invalid_argument starting "--levels: ".
HeightLevels toHeightLevels(const std::vector<double>& levels);

/// \brief Everything pcl_terrain_stepfield's options set for one frame's record.
struct StepfieldSettings {
  BlockExtractionSettings extraction;  ///< \brief the extraction
  HeightLevels levels;                 ///< \brief --levels: the blocks' level_m
};

/// \brief pcl_terrain_stepfield's settings (its extraction options and --levels) from (option
/// name, value) pairs; throws std::invalid_argument with the tool's message.
StepfieldSettings stepfieldSettingsFromKeywords(
    const std::vector<std::pair<std::string, std::string>>& keywords);

}  // namespace pcl_terrain::options
