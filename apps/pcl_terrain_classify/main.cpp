// pcl_terrain_classify: the Hough drivable-ground classifier over PCD/PLY/KITTI/NumPy files.
// Thin by design: parse options, expand inputs, classify each file (in parallel if asked), print
// in input order. Exit 0 all good, 1 some input failed, 2 usage error.
#include "classify_job.h"
#include "result_format.h"

#include <pcl_terrain/apps/batch_runner.h>
#include <pcl_terrain/apps/classifier_options.h>
#include <pcl_terrain/apps/progress_bar.h>
#include <pcl_terrain/apps/tool_main.h>
#include <pcl_terrain/common/input_files.h>

#include <pcl/console/print.h>

#include <CLI/CLI.hpp>

#include <atomic>
#include <filesystem>
#include <iostream>
#include <sstream>

using namespace pcl_terrain;
using namespace pcl_terrain::apps;
using namespace pcl_terrain::io;

namespace {
constexpr const char* kTool = "pcl_terrain_classify";

VoteKernel parseKernel(const std::string& name) {
  for (VoteKernel k : {VoteKernel::Auto, VoteKernel::Reference, VoteKernel::Portable, VoteKernel::Avx2,
                       VoteKernel::Avx512})
    if (name == toString(k)) return k;
  throw std::invalid_argument("--kernel: unknown kernel '" + name + "'");
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Classifies the terrain in front of a robot in each point cloud as floor, ramp, plateau, canyon or\n"
      "obstacle, and whether it is passable, with the plane Hough transform and decision tree of\n"
      "Poppinga, Birk and Pathak (seed 000). Inputs are in the sensor frame (x forward, y left, z up).",
      kTool};
  std::vector<std::string> inputs;
  bool json = false, quiet = false;
  std::string labels_dir, roi_text, shard_text, kernel_name = "auto";
  double inlier_distance = 0.1;
  unsigned threads = 1;
  ClassifierOptions classifier_options;
  app.add_option("inputs", inputs, "PCD, PLY, KITTI .bin, nuScenes .pcd.bin or NumPy .npy files, or directories "
                                   "(searched recursively, in name order)")
      ->required();
  app.add_flag("--json", json, "Print one JSON object per input (JSON Lines) instead of readable lines");
  app.add_option("--labels", labels_dir,
                 "Write DIR/<name>.labels.pcd per input: pcl::PointXYZL, label 1 on the drivable plane, 0 elsewhere");
  app.add_option("--inlier-distance", inlier_distance, "Band around the drivable plane for --labels [m]")
      ->capture_default_str();
  app.add_option("--roi", roi_text,
                 "Crop to XMIN,XMAX,YMIN,YMAX [m] in the levelled robot frame (origin at the sensor) first");
  app.add_option("--threads", threads, "Files classified in parallel (results identical to one thread)")
      ->capture_default_str();
  app.add_option("--shard", shard_text, "Take every N-th input starting at the k-th (0-based), as k/N");
  app.add_option("--kernel", kernel_name, "Voting implementation: auto, reference, portable, avx2, avx512")
      ->capture_default_str();
  app.add_flag("-q,--quiet", quiet, "No progress bar");
  addClassifierOptions(app, classifier_options);

  if (const std::optional<int> exit_code = parseCommandLine(app, argc, argv)) return *exit_code;

  ClassifyJob job;
  ShardSpec shard_spec;
  try {
    job.parameters = toParameters(classifier_options);
    job.kernel = parseKernel(kernel_name);
    if (!roi_text.empty()) {
      std::array<double, 4> r{};
      char c1 = 0, c2 = 0, c3 = 0;
      std::istringstream in(roi_text);
      if (!(in >> r[0] >> c1 >> r[1] >> c2 >> r[2] >> c3 >> r[3]) || c1 != ',' || c2 != ',' || c3 != ',' ||
          !(in >> std::ws).eof())
        throw std::invalid_argument("--roi: expected XMIN,XMAX,YMIN,YMAX, got '" + roi_text + "'");
      if (!(r[0] < r[1]) || !(r[2] < r[3]))
        throw std::invalid_argument("--roi: need XMIN < XMAX and YMIN < YMAX in '" + roi_text + "'");
      job.roi = r;
    }
    if (!std::isfinite(inlier_distance) || inlier_distance < 0)
      throw std::invalid_argument("--inlier-distance must be >= 0");
    if (!shard_text.empty()) shard_spec = parseShard(shard_text);
  } catch (const std::invalid_argument& e) {
    return usageError(kTool, e.what());
  }
  if (threads == 0) threads = 1;
  job.labels_dir = labels_dir;
  if (!labels_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(labels_dir, ec);
    if (ec) return usageError(kTool, "--labels: cannot create directory '" + labels_dir + "': " + ec.message());
  }
  // The library reports bad data through results; PCL's own console chatter would duplicate it.
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);

  const InputList list = expandInputs(inputs, {".pcd", ".ply", ".bin", ".npy"});
  bool any_failed = !list.errors.empty();
  for (const auto& [arg, reason] : list.errors) {
    if (json)
      std::cout << nlohmann::json{{"file", arg}, {"status", "error"}, {"error", reason}}.dump() << "\n";
    else
      std::cerr << kTool << ": " << arg << ": " << reason << "\n";
  }
  const std::vector<std::string> files = shard(list.files, shard_spec.index, shard_spec.count);

  std::vector<FileOutcome> outcomes(files.size());
  ProgressBar progress(files.size(), !quiet);
  std::atomic<bool> failed{false};
  runOrdered(
      files.size(), threads,
      [&](std::size_t i) {
        outcomes[i] = classifyFile(files[i], job);
        if (outcomes[i].result.status == ClassificationStatus::Error) failed = true;
        return json ? toJson(outcomes[i]).dump() : toLine(outcomes[i]);
      },
      [&](std::size_t i, const std::string& line) {
        progress.clear();
        const bool error = outcomes[i].result.status == ClassificationStatus::Error;
        (error && !json ? std::cerr : std::cout) << line << "\n";
        outcomes[i] = FileOutcome();  // printed: release it
      },
      [&](std::size_t done) { progress.update(done); });
  progress.clear();
  std::cout.flush();
  return (any_failed || failed) ? 1 : 0;
}
