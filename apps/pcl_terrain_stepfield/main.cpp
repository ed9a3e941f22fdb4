// pcl_terrain_stepfield: stepfield blocks (seed 003) from PCD/PLY/KITTI/NumPy files.
// Thin by design: parse options, expand inputs, run each file, print in input order.
// Exit 0 all good, 1 some input failed (each named with its reason), 2 usage error.
#include "stepfield_job.h"
#ifdef PCL_TERRAIN_STEPFIELD_PNG
#include "stepfield_png.h"
#endif

#include <pcl_terrain/common/input_files.h>

#include <pcl/console/print.h>

#include <CLI/CLI.hpp>

#include <filesystem>
#include <iostream>
#include <set>
#include <sstream>

using namespace pcl_terrain;
using namespace pcl_terrain::apps;

namespace {
constexpr const char* kTool = "pcl_terrain_stepfield";
constexpr double kDeg = M_PI / 180.0;

int usageError(const std::string& message) {
  std::cerr << kTool << ": " << message << "\nRun with --help for the options.\n";
  return 2;
}

std::vector<double> parseList(const std::string& text, const std::string& option) {
  std::vector<double> v;
  std::istringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    std::size_t used = 0;
    double x = 0;
    try {
      x = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != item.size() || !std::isfinite(x))
      throw std::invalid_argument(option + ": not a number list: '" + text + "'");
    v.push_back(x);
  }
  if (v.empty()) throw std::invalid_argument(option + ": empty list");
  return v;
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Finds the grid of a random stepfield (Radon transform over masked Sobel edges of a 2.5-D\n"
      "heightfield) and the blocks on it, with heights classified to discrete levels (Kadous et al.,\n"
      "seed 003). Inputs are in the sensor frame (x forward, y left, z up, metres); organised clouds\n"
      "are cleaned (mask, mixed pixels, smoothing) before levelling.",
      kTool};
  std::vector<std::string> inputs;
  bool json = false, no_preprocess = false;
  StepfieldJob job;
  double pitch_deg = 0, roll_deg = 0, theta_step_deg = 1.0;
  std::vector<std::string> mask_texts;
  std::string levels_text = "0.05,0.1,0.2,0.3,0.4";
  app.add_option("inputs", inputs, "PCD, PLY, KITTI .bin or NumPy .npy files, or directories (searched recursively, in name order)")
      ->required();
  app.add_flag("--json", json, "Print one JSON object per input (JSON Lines) instead of readable lines");
  app.add_option("--sensor-height", job.sensor_height,
                 "Sensor height above the floor [m], added to z after levelling so that heights are above the floor "
                 "(default 0: the cloud's z = 0 is the floor)");
  app.add_option("--sensor-pitch", pitch_deg, "Sensor pitch, positive looking down [deg] (default 0)");
  app.add_option("--sensor-roll", roll_deg, "Sensor roll [deg] (default 0)");
  app.add_flag("--no-preprocess", no_preprocess, "Organised clouds: skip masking, mixed-pixel removal and smoothing (levelling still applies)");
  app.add_option("--mask", mask_texts, "Image rectangle COL,ROW,WIDTH,HEIGHT [px] to drop (the robot body); repeatable")
      ->allow_extra_args(false);
  app.add_option("--smoothing", job.smoothing, "Range smoothing kernel, odd [px]; 1 disables (default 3)");
  app.add_option("--heightfield-cell", job.heightfield_cell, "Heightfield cell [m] (default 0.006)");
  app.add_option("--grid-cell", job.grid_cell, "Stepfield block size, a whole multiple of the heightfield cell [m] (default 0.09)");
  app.add_option("--theta-step", theta_step_deg, "Radon angle step [deg] (default 1)");
  app.add_option("--edge-threshold", job.edge_threshold, "Smallest height step that makes an edge [m] (default 0.025)");
  app.add_option("--max-grids", job.max_grids, "Most grid patches to look for (default 3)");
  app.add_option("--min-block-support", job.min_block_support, "Fewest observed heightfield cells per block (default 40)");
  app.add_option("--max-spread", job.max_spread, "Largest height spread inside a block [m] (default 0.03)");
  std::string png_dir;
#ifdef PCL_TERRAIN_STEPFIELD_PNG
  app.add_option("--png", png_dir,
                 "Also write DIR/<name>.heightfield.png, .edges.png, .accumulator.png (Radon slices) and .blocks.png "
                 "(top view) per input, <name> the file name without extension; no X display needed")
      ->type_name("DIR");
#else
  app.add_option("--png", png_dir, "Unavailable: this build has no viz module (pictures need it)")->type_name("DIR");
#endif
  app.add_option("--levels", levels_text, "Block height levels L1,L2,... [m] (default 0.05,0.1,0.2,0.3,0.4)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  }
#ifndef PCL_TERRAIN_STEPFIELD_PNG
  if (!png_dir.empty()) return usageError("--png is unavailable: pcl_terrain was built without the viz module");
#endif
  job.keep_maps = !png_dir.empty();
  try {
    job.pitch = pitch_deg * kDeg;
    job.roll = roll_deg * kDeg;
    job.theta_step = theta_step_deg * kDeg;
    job.preprocess = !no_preprocess;
    job.levels = HeightLevels(parseList(levels_text, "--levels"));
    for (const std::string& m : mask_texts) {
      const std::vector<double> r = parseList(m, "--mask");
      if (r.size() != 4 || r[2] < 0 || r[3] < 0) throw std::invalid_argument("--mask: expected COL,ROW,WIDTH,HEIGHT, got '" + m + "'");
      job.masks.push_back({int(r[0]), int(r[1]), int(r[2]), int(r[3])});
    }
    if (!std::isfinite(job.sensor_height)) throw std::invalid_argument("--sensor-height must be finite");
    if (job.smoothing < 1 || job.smoothing % 2 == 0) throw std::invalid_argument("--smoothing must be odd and >= 1");
    if (!(job.heightfield_cell > 0)) throw std::invalid_argument("--heightfield-cell must be > 0");
    if (!(job.grid_cell > 0)) throw std::invalid_argument("--grid-cell must be > 0");
    const double ratio = job.grid_cell / job.heightfield_cell;
    if (std::abs(ratio - std::round(ratio)) > 1e-6 * ratio)
      throw std::invalid_argument("--grid-cell must be a whole multiple of --heightfield-cell");
    if (!(theta_step_deg > 0 && theta_step_deg <= 90)) throw std::invalid_argument("--theta-step must be in (0, 90]");
    if (!(job.edge_threshold >= 0)) throw std::invalid_argument("--edge-threshold must be >= 0");
    if (job.max_grids < 1) throw std::invalid_argument("--max-grids must be >= 1");
    if (!(job.max_spread >= 0)) throw std::invalid_argument("--max-spread must be >= 0");
  } catch (const std::invalid_argument& e) {
    return usageError(e.what());
  }
  // Results carry the reasons; PCL's own console chatter would duplicate them.
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);

  const io::InputList list = io::expandInputs(inputs, {".pcd", ".ply", ".bin", ".npy"});
  bool failed = !list.errors.empty();
  for (const auto& [arg, reason] : list.errors) {
    if (json) std::cout << nlohmann::json{{"file", arg}, {"status", "error"}, {"error", reason}}.dump() << "\n";
    else std::cerr << kTool << ": " << arg << ": " << reason << "\n";
  }
#ifdef PCL_TERRAIN_STEPFIELD_PNG
  std::set<std::string> names;  // a repeated stem gets _2, _3, ... so no picture overwrites another
#endif
  for (const std::string& file : list.files) {
    StepfieldOutcome o = runStepfield(file, job);
#ifdef PCL_TERRAIN_STEPFIELD_PNG
    if (!png_dir.empty() && o.status != "error") {
      std::string name = std::filesystem::path(file).stem().string(), reason;
      for (int k = 2; !names.insert(name).second; ++k) name = std::filesystem::path(file).stem().string() + "_" + std::to_string(k);
      if (!writeStepfieldPngs(o, job, png_dir, name, reason)) {
        o.status = "error";
        o.error = "--png: " + reason;
      }
    }
#endif
    const bool error = o.status == "error";
    failed |= error;
    if (json) std::cout << toJson(o, job).dump() << "\n";
    else (error ? std::cerr : std::cout) << (error ? std::string(kTool) + ": " : std::string()) << toLine(o, job) << "\n";
  }
  std::cout.flush();
  return failed ? 1 : 0;
}
