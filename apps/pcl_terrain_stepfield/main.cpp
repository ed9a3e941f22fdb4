// pcl_terrain_stepfield: stepfield blocks (seed 003) from PCD/PLY/KITTI/NumPy files.
// Thin by design: parse options, expand inputs, run each file, print in input order.
// Exit 0 all good, 1 some input failed (each named with its reason), 2 usage error.
#include "stepfield_job.h"
#ifdef PCL_TERRAIN_STEPFIELD_PNG
#include "stepfield_png.h"
#endif

#include <pcl_terrain/apps/stepfield_options.h>
#include <pcl_terrain/apps/tool_main.h>
#include <pcl_terrain/common/input_files.h>

#include <pcl/console/print.h>

#include <CLI/CLI.hpp>

#include <filesystem>
#include <iostream>
#include <set>

using namespace pcl_terrain;
using namespace pcl_terrain::apps;

namespace {
constexpr const char* kTool = "pcl_terrain_stepfield";
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Finds the grid of a random stepfield (Radon transform over masked Sobel edges of a 2.5-D\n"
      "heightfield) and the blocks on it, with heights classified to discrete levels (Kadous et al.,\n"
      "seed 003). Inputs are in the sensor frame (x forward, y left, z up, metres); organised clouds\n"
      "are cleaned (mask, mixed pixels, smoothing) before levelling.",
      kTool};
  std::vector<std::string> inputs;
  bool json = false;
  StepfieldJob job;
  BlockExtractionOptions extraction;
  std::string levels_text = "0.05,0.1,0.2,0.3,0.4";
  app.add_option("inputs", inputs, "PCD, PLY, KITTI .bin or NumPy .npy files, or directories (searched recursively, in name order)")
      ->required();
  app.add_flag("--json", json, "Print one JSON object per input (JSON Lines) instead of readable lines");
  addBlockExtractionOptions(app, extraction);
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
  if (const std::optional<int> exit_code = parseCommandLine(app, argc, argv)) return *exit_code;
#ifndef PCL_TERRAIN_STEPFIELD_PNG
  if (!png_dir.empty()) return usageError(kTool, "--png is unavailable: pcl_terrain was built without the viz module");
#endif
  job.keep_maps = !png_dir.empty();
  try {
    static_cast<BlockExtractionSettings&>(job) = toBlockExtractionSettings(extraction);
    job.levels = HeightLevels(parseNumberList(levels_text, "--levels"));
  } catch (const std::invalid_argument& e) {
    return usageError(kTool, e.what());
  }
  // Results carry the reasons; PCL's own console chatter would duplicate them.
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);

  const io::InputList list = io::expandInputs(inputs, {".pcd", ".ply", ".bin", ".npy"});
  bool failed = reportInputErrors(list, json, kTool);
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
