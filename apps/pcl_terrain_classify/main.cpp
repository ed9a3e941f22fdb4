// pcl_terrain_classify: the Hough drivable-ground classifier over PCD/PLY/KITTI/NumPy files.
// Thin by design: parse options, expand inputs, run pcl_terrain::HoughTerrainPipeline on each file
// (in parallel if asked), print in input order. Exit 0 all good, 1 some input failed, 2 usage
// error.
#include "classify_job.h"
#include "result_format.h"

#include <pcl_terrain/common/cloud_io.h>
#include <pcl_terrain/apps/batch_runner.h>
#include <pcl_terrain/options/terrain_options.h>
#include <pcl_terrain/apps/tool_shell.h>
#include <pcl_terrain/common/input_files.h>
#include <pcl_terrain/common/json_lines.h>
#include <pcl_terrain/hough/classification_record.h>

#include <CLI/CLI.hpp>

#include <pcl/console/print.h>

#include <filesystem>
#include <iostream>

using namespace pcl_terrain;
using namespace pcl_terrain::apps;

namespace {
constexpr const char* kTool = "pcl_terrain_classify";
// The opening of --help: what the tool does and in which frames.
constexpr const char* kDescription = R"(
Classifies the terrain in front of a robot in each point cloud as floor, ramp, plateau, canyon or
obstacle, and whether it is passable, with the plane Hough transform and decision tree of
Poppinga, Birk and Pathak (seed 000). Inputs are in the sensor frame (x forward, y left, z up);
--roi and the plane coefficients are in the robot frame (levelled, the robot's floor at z = 0).)";
// What one --json record holds.
constexpr const char* kJsonHelp =
    "one classify/1 record per input (class, passable, plane, hits, time_ms, outputs: the files "
    "written; README)";

int runClassify(int argc, char** argv) {
  ToolShell shell(kTool, kDescription, kClassifySchema, kJsonHelp);
  CLI::App& app = shell.app();
  std::vector<std::string> inputs;
  std::string labels_dir, split_dir;
  options::HoughTerrainOptions terrain_options;
  HoughTerrainSettings settings;
  shell.addBatchInputs(inputs);
  app.add_option(
      "--labels", labels_dir,
      "Write DIR/<name>.labels.pcd per input: pcl::PointXYZL in the input's order and layout, "
      "label 1 on the "
      "drivable plane (within --inlier-distance), 0 elsewhere; repeated names get _2, _3, ...");
  app.add_option("--split", split_dir,
                 "Write DIR/<name>.ground.pcd (the points of --labels' label 1) and "
                 "DIR/<name>.nonground.pcd (the "
                 "other finite points), as pcl_sac_segmentation_plane does");
  options::addHoughTerrainOptions(app, terrain_options);
  if (const std::optional<int> exit_code = shell.parse(argc, argv)) return *exit_code;

  ClassifyJob job;
  try {
    settings = terrain_options.toSettings();
  } catch (const std::invalid_argument& e) {
    return shell.usageError(e.what());
  }
  job.pipeline = settings;
  job.labels_dir = labels_dir;
  job.split_dir = split_dir;
  for (const auto& [option, dir] :
       {std::pair<const char*, std::string>{"--labels", labels_dir}, {"--split", split_dir}}) {
    if (dir.empty()) continue;
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec || !std::filesystem::is_directory(dir))
      return shell.usageError(std::string(option) + ": cannot create directory '" + dir + "'" +
                              (ec ? ": " + ec.message() : std::string()));
  }
  // The library reports bad data through results; PCL's own console chatter would duplicate it.
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);

  const io::InputList list = io::expandInputs(inputs, io::cloudExtensions());
  shell.reportInputErrors(list);
  const std::vector<std::string> files =
      io::shard(list.files, shell.shard().index, shell.shard().count);
  // Output names are fixed in input order before the work is spread over threads.
  OutputNames names;
  std::vector<std::string> stems;
  for (const std::string& f : files) stems.push_back(names.claim(f));

  runBatch(shell, files.size(), [&](std::size_t i) {
    const FileOutcome outcome = classifyFile(files[i], stems[i], job);
    return BatchLine{
        shell.json() ? io::toJsonLine(toJson(outcome, settings.classifier.mount)) : toLine(outcome),
        outcome.result.status == Status::Error};
  });
  return shell.exitCode();
}
}  // namespace

int main(int argc, char** argv) {
  return runGuarded(kTool, [&] { return runClassify(argc, argv); });
}
