#include "render_cli.h"

#include <pcl_terrain/apps/classifier_options.h>

#include <CLI/CLI.hpp>

#include <cstdio>
#include <iostream>
#include <stdexcept>

namespace pcl_terrain::render_app {
namespace {

void parseSize(const std::string& text, int& w, int& h) {
  int a = 0, b = 0;
  char x = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &a, &x, &b, &extra) != 3 || (x != 'x' && x != 'X'))
    throw std::invalid_argument("--size '" + text + "': expected WxH in pixels, e.g. 1024x640");
  if (a < 320 || b < 240 || a > 8192 || b > 8192)
    throw std::invalid_argument("--size '" + text + "': each side must be 320..8192 x 240..8192 px");
  w = a;
  h = b;
}

}  // namespace

ParseResult parseCommandLine(int argc, char** argv, RenderRequest& r) {
  CLI::App app{
      "pcl_terrain_render: off-screen pictures of the Hough plane classifier's parameter space.\n"
      "Views: --histogram (flattened histogram, seed 000 Fig. 9), --volume (iso-contours on planes\n"
      "normal to d, Fig. 10/11; needs OpenGL, so an X display: run under xvfb-run -a), --sorted (bins\n"
      "sorted by hits, seed 001 Fig. 6), --cloud (points by label from the sensor). The other views\n"
      "and the exports need no display. Files: OUT_DIR/<input stem>_<view>.png, _hough.vti, _hough.csv.\n"
      "Exit: 0 all good, 1 some inputs failed (each named), 2 usage error or no display for --volume.",
      "pcl_terrain_render"};
  app.get_formatter()->column_width(34);
  bool all = false;
  std::string size = "1024x640";
  app.add_option("inputs", r.inputs, "point clouds (.pcd .ply .bin .npy) or directories of them")->required();
  app.add_option("-o,--output", r.out_dir, "output directory (created if missing)")->required();
  app.add_flag("--all", all, "all four views");
  app.add_flag("--histogram", r.histogram, "view 1: flattened Hough histogram");
  app.add_flag("--volume", r.volume, "view 2: volumetric iso-contours (needs an X display)");
  app.add_flag("--sorted", r.sorted, "view 3: bins sorted by magnitude");
  app.add_flag("--cloud", r.cloud, "view 4: cloud coloured by plane / rest from the sensor");
  app.add_flag("--export-vti", r.export_vti, "write the raw accumulator as VTK image data (.vti)");
  app.add_flag("--export-csv", r.export_csv, "write the raw accumulator as CSV (rho_x_deg,rho_y_deg,d_m,count)");
  app.add_flag("--classify", r.classify, "overlay class, passable and the three tests in a corner");
  app.add_option("--size", size, "image size WxH [px]")->capture_default_str();
  app.add_flag("-q,--quiet", r.quiet, "no per-file line on stdout (errors still go to stderr)");
  app.add_flag("-v,--verbose", r.verbose, "also print the time of every view and export");
  app.add_flag("--json", r.json, "JSON Lines on stdout, one object per input (failed ones too)");
  // The classifier's options come from the shared CLI piece, so names, help and meaning are
  // exactly pcl_terrain_classify's.
  apps::ClassifierOptions classifier;
  apps::addClassifierOptions(app, classifier);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    std::cout << app.help();
    return {false, 0};
  } catch (const CLI::ParseError& e) {
    std::cerr << "pcl_terrain_render: " << e.what() << " (see --help)\n";
    return {false, 2};
  }
  try {
    if (all) r.histogram = r.volume = r.sorted = r.cloud = true;
    if (!r.histogram && !r.volume && !r.sorted && !r.cloud && !r.export_vti && !r.export_csv)
      throw std::invalid_argument("nothing to write: give --all, a view flag or --export-vti/--export-csv");
    parseSize(size, r.width, r.height);
    r.parameters = apps::toParameters(classifier);  // validates, naming the bad option
  } catch (const std::invalid_argument& e) {
    std::cerr << "pcl_terrain_render: " << e.what() << " (see --help)\n";
    return {false, 2};
  }
  return {true, 0};
}

}  // namespace pcl_terrain::render_app
