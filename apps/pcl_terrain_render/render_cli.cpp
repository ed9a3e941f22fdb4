#include "render_cli.h"

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace pcl_terrain::render_app {
namespace {

// "MIN,MAX" in degrees -> radians; throws std::invalid_argument naming the option.
std::pair<double, double> parseRange(const std::string& option, const std::string& text) {
  const auto comma = text.find(',');
  try {
    if (comma == std::string::npos) throw std::invalid_argument("");
    std::size_t used = 0;
    const double lo = std::stod(text.substr(0, comma), &used);
    if (used != comma) throw std::invalid_argument("");
    const std::string rest = text.substr(comma + 1);
    const double hi = std::stod(rest, &used);
    if (used != rest.size()) throw std::invalid_argument("");
    return {deg2rad(lo), deg2rad(hi)};
  } catch (const std::exception&) {
    throw std::invalid_argument(option + " '" + text + "': expected MIN,MAX in degrees, e.g. -45,18");
  }
}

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
  std::string size = "1024x640", preset = "paper", rho_x_range, rho_y_range;
  std::optional<double> angle_res, d_min, d_max, d_res, tm, th, tp, max_step, max_incline, height, pitch, roll;
  std::optional<int> tn;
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
  auto* g = "Classifier (same names as pcl_terrain_classify; defaults are the preset's)";
  app.add_option("--preset", preset, "paper (seed 000) or planetary (seed 001)")
      ->check(CLI::IsMember({"paper", "planetary"}))->capture_default_str()->group(g);
  app.add_option("--angle-resolution", angle_res, "angle step [deg] (paper: 9)")->group(g);
  app.add_option("--rho-x-range", rho_x_range, "MIN,MAX of rho_x [deg] (paper: -45,18)")->group(g);
  app.add_option("--rho-y-range", rho_y_range, "MIN,MAX of rho_y [deg] (paper: -45,45)")->group(g);
  app.add_option("--d-min", d_min, "lower edge of the distance axis [m] (paper: -1)")->group(g);
  app.add_option("--d-max", d_max, "upper edge of the distance axis [m] (paper: 2)")->group(g);
  app.add_option("--d-resolution", d_res, "distance bin width [m] (paper: 0.1)")->group(g);
  app.add_option("--tm", tm, "peak fraction of hits(bin_max) (paper: 2/3)")->group(g);
  app.add_option("--th", th, "floor fraction of #PC (paper: 1/3)")->group(g);
  app.add_option("--tn", tn, "fewest peak bins that mean obstacle (paper: 7)")->group(g);
  app.add_option("--tp", tp, "bin_max fraction of #PC (paper: 1/5)")->group(g);
  app.add_option("--max-step", max_step, "largest passable step [m] (0.2)")->group(g);
  app.add_option("--max-incline", max_incline, "largest passable incline [deg] (35)")->group(g);
  app.add_option("--sensor-height", height, "sensor height above the floor [m] (0.5)")->group(g);
  app.add_option("--sensor-pitch", pitch, "sensor pitch, positive looking down [deg] (0)")->group(g);
  app.add_option("--sensor-roll", roll, "sensor roll [deg] (0)")->group(g);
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
    HoughClassifierParameters& p = r.parameters;
    p = HoughClassifierParameters::preset(preset);
    if (angle_res) p.space.angular_resolution = deg2rad(*angle_res);
    if (!rho_x_range.empty()) std::tie(p.space.rho_x_min, p.space.rho_x_max) = parseRange("--rho-x-range", rho_x_range);
    if (!rho_y_range.empty()) std::tie(p.space.rho_y_min, p.space.rho_y_max) = parseRange("--rho-y-range", rho_y_range);
    if (d_min) p.space.d_min = *d_min;
    if (d_max) p.space.d_max = *d_max;
    if (d_res) p.space.d_resolution = *d_res;
    if (tm) p.thresholds.t_m = *tm;
    if (th) p.thresholds.t_h = *th;
    if (tn) p.thresholds.t_n = *tn;
    if (tp) p.thresholds.t_p = *tp;
    if (max_step) p.limits.max_step = *max_step;
    if (max_incline) p.limits.max_incline = deg2rad(*max_incline);
    if (height) p.mount.height = *height;
    if (pitch) p.mount.pitch = deg2rad(*pitch);
    if (roll) p.mount.roll = deg2rad(*roll);
    p.validate();
  } catch (const std::invalid_argument& e) {
    std::cerr << "pcl_terrain_render: " << e.what() << " (see --help)\n";
    return {false, 2};
  }
  return {true, 0};
}

}  // namespace pcl_terrain::render_app
