#include "render_cli.h"

#include <pcl_terrain/options/classifier_options.h>
#include <pcl_terrain/options/mount_options.h>

#include <CLI/CLI.hpp>

#include <cstdio>
#include <iostream>
#include <stdexcept>

namespace pcl_terrain::apps {
std::optional<int> parseCommandLine(ToolShell& shell, int argc, char** argv, RenderRequest& r) {
  CLI::App& app = shell.app();
  app.get_formatter()->column_width(34);
  bool all = false;
  std::vector<int> size{r.width, r.height};
  shell.addCloudInputs(r.inputs);
  app.add_option("-o,--output", r.out_dir, "output directory (created if missing)")->required();
  app.add_flag("--all", all, "all four views");
  app.add_flag("--histogram", r.histogram, "view 1: flattened Hough histogram");
  app.add_flag("--volume", r.volume, "view 2: volumetric iso-contours (needs an X display)");
  app.add_flag("--sorted", r.sorted, "view 3: bins sorted by magnitude");
  app.add_flag("--cloud", r.cloud, "view 4: cloud coloured by plane / rest from the sensor");
  app.add_flag("--export-vti", r.export_vti, "write the raw accumulator as VTK image data (.vti)");
  app.add_flag("--export-csv", r.export_csv,
               "write the raw accumulator as CSV (rho_x_deg,rho_y_deg,d_m,count)");
  app.add_flag("--classify", r.classify, "overlay class, passable and the three tests in a corner");
  app.add_option("--size", size, "image size WxH [px], each side 320..8192 x 240..8192")
      ->delimiter('x')
      ->expected(2)
      ->allow_extra_args(false)
      ->default_str("1024x640");
  app.add_flag("-v,--verbose", r.verbose, "also print the time of every view and export");
  // The classifier's options come from the shared CLI piece, so names, help and meaning are
  // exactly pcl_terrain_classify's.
  options::ClassifierOptions classifier;
  options::MountOptions mount;
  options::addMountOptions(app, mount);
  options::addClassifierOptions(app, classifier);
  if (const std::optional<int> exit_code = shell.parse(argc, argv)) return exit_code;
  try {
    if (all) r.histogram = r.volume = r.sorted = r.cloud = true;
    if (!r.histogram && !r.volume && !r.sorted && !r.cloud && !r.export_vti && !r.export_csv)
      throw std::invalid_argument(
          "nothing to write: give --all, a view flag or --export-vti/--export-csv");
    if (size[0] < 320 || size[1] < 240 || size[0] > 8192 || size[1] > 8192)
      throw std::invalid_argument("--size: each side must be 320..8192 x 240..8192 px");
    r.width = size[0];
    r.height = size[1];
    r.parameters = toParameters(classifier, mount.toMount());  // validates, naming the bad value
    r.input_frame = mount.frame();
  } catch (const std::invalid_argument& e) {
    return shell.usageError(e.what());
  }
  return std::nullopt;
}

}  // namespace pcl_terrain::apps
