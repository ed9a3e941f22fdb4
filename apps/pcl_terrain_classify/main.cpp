// pcl_terrain_classify: the Hough drivable-ground classifier over PCD/PLY/KITTI/NumPy files.
// Thin by design: parse options, expand inputs, run pcl_terrain::HoughTerrainPipeline on each file
// (in parallel if asked), print in input order. Exit 0 all good, 1 some input failed, 2 usage error.
#include "classify_job.h"
#include "result_format.h"

#include <pcl_terrain/apps/batch_runner.h>
#include <pcl_terrain/apps/classifier_options.h>
#include <pcl_terrain/apps/mount_options.h>
#include <pcl_terrain/apps/tool_shell.h>
#include <pcl_terrain/common/input_files.h>
#include <pcl_terrain/common/json_lines.h>
#include <pcl_terrain/hough/classification_record.h>

#include <pcl/console/print.h>

#include <filesystem>
#include <iostream>

using namespace pcl_terrain;
using namespace pcl_terrain::apps;

namespace {
constexpr const char* kTool = "pcl_terrain_classify";

VoteKernel parseKernel(const std::string& name) {
  if (const std::optional<VoteKernel> k = voteKernelFromString(name)) return *k;
  throw std::invalid_argument("--kernel: unknown kernel '" + name + "'");
}

int runClassify(int argc, char** argv) {
  ToolShell shell(kTool,
                  "Classifies the terrain in front of a robot in each point cloud as floor, ramp, plateau, canyon or\n"
                  "obstacle, and whether it is passable, with the plane Hough transform and decision tree of\n"
                  "Poppinga, Birk and Pathak (seed 000). Inputs are in the sensor frame (x forward, y left, z up);\n"
                  "--roi and the plane coefficients are in the robot frame (levelled, the robot's floor at z = 0).",
                  kClassifySchema);
  CLI::App& app = shell.app();
  std::vector<std::string> inputs;
  std::string labels_dir, kernel_name = "auto";
  std::vector<double> roi;
  HoughTerrainSettings settings;
  ClassifierOptions classifier_options;
  MountOptions mount_options;
  app.add_option("inputs", inputs, "PCD, PLY, KITTI .bin, nuScenes .pcd.bin or NumPy .npy files, or directories "
                                   "(searched recursively, in name order)")
      ->required();
  shell.addJsonFlag("one classify/1 record per input (class, passable, plane, hits, time_ms; README)");
  shell.addQuietFlag();
  shell.addBatchOptions();
  app.add_option("--labels", labels_dir,
                 "Write DIR/<name>.labels.pcd per input: pcl::PointXYZL in the input's order and layout, label 1 on the "
                 "drivable plane (within --inlier-distance), 0 elsewhere; repeated names get _2, _3, ...");
  app.add_option("--inlier-distance", settings.inlier_distance, "Band around the drivable plane for --labels [m]")
      ->capture_default_str();
  app.add_option("--roi", roi, "Crop to XMIN,XMAX,YMIN,YMAX [m] in the robot frame first")->delimiter(',')->expected(4)->allow_extra_args(false);
  app.add_option("--kernel", kernel_name, "Voting implementation: auto, reference, portable, avx2, avx512")
      ->capture_default_str();
  addMountOptions(app, mount_options);
  addClassifierOptions(app, classifier_options);
  if (const std::optional<int> exit_code = shell.parse(argc, argv)) return *exit_code;

  ClassifyJob job;
  try {
    settings.classifier = toParameters(classifier_options, mount_options.toMount());
    settings.kernel = parseKernel(kernel_name);
    if (!roi.empty()) settings.region = RobotRegion{roi[0], roi[1], roi[2], roi[3]};
    settings.validate();  // the library's one check, naming the value
  } catch (const std::invalid_argument& e) {
    return shell.usageError(e.what());
  }
  job.pipeline = settings;
  job.labels_dir = labels_dir;
  if (!labels_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(labels_dir, ec);
    if (ec || !std::filesystem::is_directory(labels_dir))
      return shell.usageError("--labels: cannot create directory '" + labels_dir + "'" +
                              (ec ? ": " + ec.message() : std::string()));
  }
  // The library reports bad data through results; PCL's own console chatter would duplicate it.
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);

  const io::InputList list = io::expandInputs(inputs, {".pcd", ".ply", ".bin", ".npy"});
  shell.reportInputErrors(list);
  const std::vector<std::string> files = io::shard(list.files, shell.shard().index, shell.shard().count);
  // Output names are fixed in input order before the work is spread over threads.
  OutputNames names;
  std::vector<std::string> stems;
  for (const std::string& f : files) stems.push_back(names.claim(f));

  std::vector<FileOutcome> outcomes(files.size());
  const auto progress = shell.progress(files.size());
  runOrdered(
      files.size(), shell.threads(),
      [&](std::size_t i) {
        outcomes[i] = classifyFile(files[i], stems[i], job);
        return shell.json() ? io::toJsonLine(toJson(outcomes[i], settings.classifier.mount)) : toLine(outcomes[i]);
      },
      [&](std::size_t i, const std::string& line) {
        progress->clear();
        if (outcomes[i].result.status == Status::Error) {
          shell.markFailed();
          (shell.json() ? std::cout : std::cerr) << (shell.json() ? "" : std::string(kTool) + ": ") << line << "\n";
        } else {
          std::cout << line << "\n";
        }
        outcomes[i] = FileOutcome();  // printed: release it
      },
      [&](std::size_t done) { progress->update(done); });
  progress->clear();
  std::cout.flush();
  return shell.exitCode();
}
}  // namespace

int main(int argc, char** argv) {
  return runGuarded(kTool, [&] { return runClassify(argc, argv); });
}
