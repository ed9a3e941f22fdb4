#pragma once
/// \file ground_options.h
/// \brief Every option of pcl_terrain_ground's segmentation (preset, mount, attitude, zones,
/// limits, kernel), registered once for the tool and for the Python module, so both take the same
/// names, defaults and checks.

#include <pcl_terrain/options/cli_fwd.h>
#include <pcl_terrain/options/mount_options.h>
#include <pcl_terrain/ground/ground_segmentation_settings.h>

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace pcl_terrain::options {

/// \brief The options as typed (degrees; unset optionals keep the preset's values).
struct GroundOptions {
  MountOptions mount;                     ///< \brief --sensor-*, --input-frame
  std::string preset = "lidar";           ///< \brief --preset: lidar, survey or indoor
  std::string attitude = "auto";          ///< \brief --attitude: auto, mount or scan
  bool estimate_height = false;           ///< \brief --estimate-height
  bool camera_frame = false;              ///< \brief --camera-frame: x right, y down, z forward
  std::optional<double> min_range;        ///< \brief --min-range [m]
  std::optional<double> max_range;        ///< \brief --max-range [m]
  std::optional<double> cell_size;        ///< \brief --cell-size [m]
  std::optional<double> cell_growth;      ///< \brief --cell-growth [fraction of range]
  std::optional<double> max_step;         ///< \brief --max-step [m]
  std::optional<double> max_incline_deg;  ///< \brief --max-incline [deg]
  std::string kernel = "auto";            ///< \brief --kernel
  /// \brief The segmentation's settings; app says whether --sensor-pitch or --sensor-roll was
  /// given (then --attitude auto trusts the mount). Throws std::invalid_argument naming the value.
  GroundSegmentationSettings toSettings(const CLI::App& app) const;
};

/// \brief Registers every option of GroundOptions on app.
void addGroundOptions(CLI::App& app, GroundOptions& options);

/// \brief Settings from (option name, value) pairs as a script gives them (the names and values of
/// terrainSettingsFromKeywords); throws std::invalid_argument with the tool's message.
GroundSegmentationSettings groundSettingsFromKeywords(
    const std::vector<std::pair<std::string, std::string>>& keywords);

}  // namespace pcl_terrain::options
