#include <pcl_terrain/options/terrain_options.h>

#include <pcl_terrain/options/keyword_options.h>

#include <CLI/CLI.hpp>

#include <optional>
#include <stdexcept>

namespace pcl_terrain::options {

VoteKernel parseKernelOption(const std::string& name) {
  if (const std::optional<VoteKernel> k = fromString<VoteKernel>(name)) return *k;
  throw std::invalid_argument("--kernel: unknown kernel '" + name + "'");
}

std::string kernelOptionHelp() {
  return "Voting implementation: " + enumNameList<VoteKernel>();
}

void addHoughTerrainOptions(CLI::App& app, HoughTerrainOptions& o) {
  app.add_option("--inlier-distance", o.inlier_distance,
                 "Band around the drivable plane for --labels and --split [m]")
      ->capture_default_str();
  app.add_option("--roi", o.roi, "Crop to XMIN,XMAX,YMIN,YMAX [m] in the robot frame first")
      ->delimiter(',')
      ->expected(4)
      ->allow_extra_args(false);
  app.add_option("--kernel", o.kernel, kernelOptionHelp())->capture_default_str();
  addMountOptions(app, o.mount);
  addClassifierOptions(app, o.classifier);
}

HoughTerrainSettings HoughTerrainOptions::toSettings() const {
  HoughTerrainSettings s;
  s.classifier = toParameters(classifier, mount.toMount());
  s.input_frame = mount.frame();
  s.kernel = parseKernelOption(kernel);
  s.inlier_distance = inlier_distance;
  if (!roi.empty()) s.region = RobotRegion{roi[0], roi[1], roi[2], roi[3]};
  s.validate();  // the library's one check, naming the value
  return s;
}

HoughTerrainSettings terrainSettingsFromKeywords(
    const std::vector<std::pair<std::string, std::string>>& keywords) {
  CLI::App app("options");
  HoughTerrainOptions options;
  addHoughTerrainOptions(app, options);
  parseKeywords(app, keywords);
  return options.toSettings();
}

}  // namespace pcl_terrain::options
