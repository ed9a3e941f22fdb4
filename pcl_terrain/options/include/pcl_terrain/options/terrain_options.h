#pragma once
/// \file terrain_options.h
/// \brief Every option of pcl_terrain_classify's frame -> decision chain (classifier, mount, region
/// of interest, inlier band, kernel), registered once for the tool and for the Python module, so
/// both take the same names, defaults and checks.

#include <pcl_terrain/options/cli_fwd.h>
#include <pcl_terrain/options/classifier_options.h>
#include <pcl_terrain/options/mount_options.h>
#include <pcl_terrain/hough/hough_terrain_pipeline.h>

#include <string>
#include <utility>
#include <vector>

namespace pcl_terrain::options {

/// \brief The options as typed (degrees, lists).
struct HoughTerrainOptions {
  ClassifierOptions classifier;  ///< \brief --preset, --angle-resolution, --tm, ...
  MountOptions mount;            ///< \brief --sensor-*, --input-frame
  std::vector<double> roi;       ///< \brief --roi XMIN,XMAX,YMIN,YMAX [m], robot frame
  /// \brief --inlier-distance [m]
  double inlier_distance = HoughTerrainSettings().inlier_distance;
  std::string kernel = "auto";  ///< \brief --kernel
  /// \brief The pipeline's settings; throws std::invalid_argument naming the bad value.
  HoughTerrainSettings toSettings() const;
};

/// \brief The --kernel value as a VoteKernel; throws std::invalid_argument naming the option.
VoteKernel parseKernelOption(const std::string& name);
/// \brief --kernel's help: "Voting implementation: " and the kernel names.
std::string kernelOptionHelp();

/// \brief Registers every option of HoughTerrainOptions on app.
void addHoughTerrainOptions(CLI::App& app, HoughTerrainOptions& options);

/// \brief Settings from (option name, value) pairs as a script gives them: names are the long
/// options without "--" and with '-' as '_' (sensor_height, rho_x_range), values as typed on a
/// command line
/// ("0.5", "-45,18", "true"); a flag is set by "true". Throws std::invalid_argument with the
/// message the tool would print (unknown name, bad value, impossible setting).
HoughTerrainSettings terrainSettingsFromKeywords(
    const std::vector<std::pair<std::string, std::string>>& keywords);

}  // namespace pcl_terrain::options
