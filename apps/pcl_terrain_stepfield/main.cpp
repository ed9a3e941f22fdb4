// pcl_terrain_stepfield: stepfield blocks (seed 003) from PCD/PLY/KITTI/NumPy files.
// Thin by design: parse options, expand inputs, run pcl_terrain::BlockTerrainExtractor on each file
// (in parallel if asked), print in input order.
// Exit 0 all good, 1 some input failed (each named with its reason), 2 usage error.
#include "stepfield_job.h"
#ifdef PCL_TERRAIN_STEPFIELD_PNG
#include "stepfield_png.h"
#endif

#include <pcl_terrain/common/cloud_io.h>
#include <pcl_terrain/apps/batch_runner.h>
#include <pcl_terrain/options/stepfield_options.h>
#include <pcl_terrain/apps/tool_shell.h>
#include <pcl_terrain/common/input_files.h>
#include <pcl_terrain/common/json_lines.h>

#include <CLI/CLI.hpp>

#include <pcl/console/print.h>

#include <iostream>

using namespace pcl_terrain;
using namespace pcl_terrain::apps;

namespace {
constexpr const char* kTool = "pcl_terrain_stepfield";
// The opening of --help: what the tool does and in which frames.
constexpr const char* kDescription = R"(
Finds the grid of a random stepfield (Radon transform over masked Sobel edges of a 2.5-D
heightfield) and the blocks on it, with heights classified to discrete levels (Kadous et al.,
seed 003). Inputs are in the sensor frame (x forward, y left, z up, metres); organised clouds
are cleaned (mask, mixed pixels, smoothing) before levelling. Grids and blocks are in the robot
frame (levelled, the robot's floor at z = 0).)";
// What one --json record holds.
constexpr const char* kJsonHelp =
    "one stepfield/1 record per input (grids, blocks with heights and levels, time_ms)";

int runStepfieldTool(int argc, char** argv) {
  ToolShell shell(kTool, kDescription, kStepfieldSchema, kJsonHelp);
  CLI::App& app = shell.app();
  std::vector<std::string> inputs;
  StepfieldJob job;
  options::BlockExtractionOptions extraction;
  std::vector<double> levels = HeightLevels().levels();
  shell.addBatchInputs(inputs);
  options::addBlockExtractionOptions(app, extraction);
  std::string png_dir;
#ifdef PCL_TERRAIN_STEPFIELD_PNG
  app.add_option("--png", png_dir,
                 "Also write DIR/<name>.heightfield.png, .edges.png, .accumulator.png (Radon "
                 "slices) and .blocks.png "
                 "(top view) per input, <name> the file name without extension (repeated names get "
                 "_2, _3, ...); no X "
                 "display needed")
      ->type_name("DIR");
#else
  app.add_option("--png", png_dir, "Unavailable: this build has no viz module (pictures need it)")
      ->type_name("DIR");
#endif
  options::addLevelsOption(app, levels, "the blocks' level_m");
  if (const std::optional<int> exit_code = shell.parse(argc, argv)) return *exit_code;
#ifndef PCL_TERRAIN_STEPFIELD_PNG
  if (!png_dir.empty())
    return shell.usageError("--png is unavailable: pcl_terrain was built without the viz module");
#endif
  job.keep_maps = !png_dir.empty();
  try {
    static_cast<BlockExtractionSettings&>(job) = options::toBlockExtractionSettings(extraction);
    job.levels = options::toHeightLevels(levels);
  } catch (const std::invalid_argument& e) {
    return shell.usageError(e.what());
  }
  // Results carry the reasons; PCL's own console chatter would duplicate them.
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);

  const io::InputList list = io::expandInputs(inputs, io::cloudExtensions());
  shell.reportInputErrors(list);
  const std::vector<std::string> files =
      io::shard(list.files, shell.shard().index, shell.shard().count);
  OutputNames names;  // fixed in input order, so pictures never overwrite each other and runs agree
  std::vector<std::string> stems;
  for (const std::string& f : files) stems.push_back(names.claim(f));
  runBatch(shell, files.size(), [&](std::size_t i) {
    StepfieldOutcome o = runStepfield(files[i], job);
#ifdef PCL_TERRAIN_STEPFIELD_PNG
    std::string reason;
    if (!png_dir.empty() && !o.failed() && !writeStepfieldPngs(o, job, png_dir, stems[i], reason))
      o.fail("--png: " + reason);
#endif
    if (!shell.json()) return BatchLine{toLine(o, job), o.failed()};
    const nlohmann::json record = toRecord(o, job);
    return BatchLine{io::toJsonLine(record), o.failed()};
  });
  return shell.exitCode();
}
}  // namespace

int main(int argc, char** argv) {
  return runGuarded(kTool, [&] { return runStepfieldTool(argc, argv); });
}
