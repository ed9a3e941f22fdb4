// pcl_terrain_ground: the ground of whole scans (360-degree LiDAR, survey clouds, RGB-D frames)
// with pcl_terrain::HoughGroundSegmentation: per-point labels, ground / non-ground clouds,
// traversability grid. Thin by design: parse options, expand inputs, segment each file (in parallel
// if asked), print in input order. Exit 0 all good, 1 some input failed (each named with its
// reason), 2 usage error.
#include "ground_format.h"
#include "ground_job.h"
#include "ground_png.h"

#include <pcl_terrain/apps/batch_runner.h>
#include <pcl_terrain/apps/mount_options.h>
#include <pcl_terrain/apps/terrain_options.h>
#include <pcl_terrain/apps/tool_shell.h>
#include <pcl_terrain/common/input_files.h>
#include <pcl_terrain/common/json_lines.h>
#include <pcl_terrain/hough/ground_record.h>

#include <pcl/console/print.h>

#include <Eigen/Geometry>

#include <filesystem>
#include <iostream>

using namespace pcl_terrain;
using namespace pcl_terrain::apps;

namespace {
constexpr const char* kTool = "pcl_terrain_ground";

// A camera's optical frame (x right, y down, z forward) seen from the REP-103 sensor frame.
SensorMount cameraMount(const SensorMount& mount) {
  Eigen::Matrix3d sensor_from_optical;
  sensor_from_optical << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  Eigen::Isometry3d t = mount.robotFromSensor();
  t.linear() = t.linear() * sensor_from_optical;
  return SensorMount::fromTransform(t);
}

bool makeDirectory(const std::string& dir, std::string& error) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (!ec && std::filesystem::is_directory(dir)) return true;
  error = "cannot create directory '" + dir + "'" + (ec ? ": " + ec.message() : std::string());
  return false;
}

int runGround(int argc, char** argv) {
  ToolShell shell(
      kTool,
      "Segments the ground of whole scans, 360-degree LiDAR sweeps, georeferenced survey clouds "
      "or\n"
      "RGB-D frames, with cell-wise plane Hough votes around the sensor (docs/GROUND.md). Inputs "
      "are\n"
      "in the sensor frame (x forward, y left, z up, metres; --camera-frame for x right, y down, "
      "z\n"
      "forward); grids are in the robot frame (levelled, the ground under the sensor at z = 0).\n"
      "Coordinates beyond 1e4 m (UTM, ECEF-like) are re-centred in double precision, beyond 1e7 m "
      "refused.",
      kGroundSchema);
  CLI::App& app = shell.app();
  const GroundSegmentationSettings defaults;
  std::vector<std::string> inputs;
  std::string preset = "lidar", attitude = "auto", kernel_name = "auto";
  std::optional<double> min_range, max_range, cell_size, cell_growth, max_step, max_incline_deg;
  bool estimate_height = false, camera_frame = false, no_png = false;
  GroundJob job;
  MountOptions mount_options;
  app.add_option("inputs", inputs,
                 "PCD, PLY, KITTI .bin, nuScenes .pcd.bin or NumPy .npy files, or directories "
                 "(searched recursively, in name order)")
      ->required();
  shell.addJsonFlag(
      "one ground/1 record per input (points, ground_points, cells, passable_cells, time_ms; "
      "docs/GROUND.md)");
  shell.addQuietFlag();
  shell.addBatchOptions();
  addMountOptions(app, mount_options);
  app.add_option("--preset", preset,
                 "Defaults for the kind of data: lidar (a spinning LiDAR on a vehicle), survey "
                 "(georeferenced "
                 "airborne/mapping clouds: levelled, height searched, uniform 5 m cells, range to "
                 "the cloud's extent), "
                 "indoor (room scans, RGB-D: 0.5 m cells, 20 m, height searched)")
      ->capture_default_str();
  app.add_option("--attitude", attitude,
                 "auto: level the scan by the ground around the sensor unless --sensor-pitch or "
                 "--sensor-roll is "
                 "given; mount: trust the mount's pitch and roll; scan: estimate it from the scan "
                 "in any case")
      ->capture_default_str();
  app.add_flag("--estimate-height", estimate_height,
               "Search the ground's height under the sensor instead of expecting it at "
               "--sensor-height (+-1.6 m)");
  app.add_flag("--camera-frame", camera_frame,
               "Inputs are in a camera's optical frame: x right, y down, z forward");
  app.add_option("--min-range", min_range,
                 "Points horizontally nearer to the sensor never vote (vehicle body; no-returns at "
                 "the origin never "
                 "do) [m] (lidar: " +
                     std::to_string(defaults.zones.min_range).substr(0, 4) + ")");
  app.add_option("--max-range", max_range,
                 "Points farther never vote and are non-ground [m] (lidar: 80)");
  app.add_option("--cell-size", cell_size,
                 "Cells near the sensor are this long and wide [m] (lidar: 2)");
  app.add_option("--cell-growth", cell_growth,
                 "Cells widen to this fraction of their range [fraction] (lidar: 0.1)");
  app.add_option("--max-step", max_step, "Largest passable step between cells [m] (0.2)");
  app.add_option("--max-incline", max_incline_deg, "Largest passable incline [deg] (35)");
  app.add_option("--labels", job.labels_dir,
                 "Write DIR/<name>.labels.pcd per input: pcl::PointXYZL in the input's order and "
                 "layout, label 1 "
                 "ground, 0 the rest; repeated names get _2, _3, ...")
      ->type_name("DIR");
  app.add_option("--split", job.split_dir,
                 "Write DIR/<name>.ground.pcd and DIR/<name>.nonground.pcd (finite points)")
      ->type_name("DIR");
  app.add_option(
         "--grid", job.grid_dir,
         std::string("Write the traversability grid: DIR/<name>.grid.pcd (cell centres with class, "
                     "passable, "
                     "step, incline, roughness, counts), .grid.csv") +
             (gridPngAvailable() ? " and .grid.png (a picture with a legend; no X display needed)"
                                 : " (this build has no viz module: no .grid.png)"))
      ->type_name("DIR");
  app.add_flag("--no-grid-png", no_png, "With --grid, skip the picture");
  app.add_flag("--sequence", job.sequence,
               "The inputs are one sensor's scans in time order: cell planes carry over as priors "
               "(processed one "
               "after another, whatever --threads says)");
  app.add_option("--kernel", kernel_name,
                 "Voting implementation: auto, reference, portable, avx2, avx512")
      ->capture_default_str();
  if (const std::optional<int> exit_code = shell.parse(argc, argv)) return *exit_code;

  try {
    GroundSegmentationSettings& s = job.settings;
    s = GroundSegmentationSettings::preset(preset);
    const bool attitude_given = app.count("--sensor-pitch") > 0 || app.count("--sensor-roll") > 0;
    if (attitude != "auto" && attitude != "mount" && attitude != "scan")
      throw std::invalid_argument("--attitude: '" + attitude + "' is not auto, mount or scan");
    if (attitude == "mount" || (attitude == "auto" && attitude_given))
      s.seed.estimate_attitude = false;
    if (attitude == "scan") s.seed.estimate_attitude = true;
    s.mount = mount_options.toMount();
    if (camera_frame) s.mount = cameraMount(s.mount);
    if (estimate_height) s.seed.estimate_height = true;
    if (min_range) s.zones.min_range = *min_range;
    if (max_range) s.zones.max_range = *max_range;
    if (cell_size) s.zones.cell_size = *cell_size;
    if (cell_growth) s.zones.growth = *cell_growth;
    if (max_step) s.decision.limits.max_step = *max_step;
    if (max_incline_deg) s.decision.limits.max_incline = deg2rad(*max_incline_deg);
    s.vote.kernel = parseKernelOption(kernel_name);
    s.use_priors = job.sequence;
    if (max_range || cell_size) s.zones.fit_to_cloud = false;  // the user's layout, not the cloud's
    s.validate();  // the library's one check, naming the field
  } catch (const std::invalid_argument& e) {
    return shell.usageError(e.what());
  }
  job.grid_png = !job.grid_dir.empty() && !no_png && gridPngAvailable();
  for (const std::string* dir : {&job.labels_dir, &job.split_dir, &job.grid_dir}) {
    std::string error;
    if (!dir->empty() && !makeDirectory(*dir, error)) return shell.usageError(error);
  }
  // The library reports bad data through results; PCL's own console chatter would duplicate it.
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);

  const io::InputList list = io::expandInputs(inputs, {".pcd", ".ply", ".bin", ".npy"});
  shell.reportInputErrors(list);
  const std::vector<std::string> files =
      io::shard(list.files, shell.shard().index, shell.shard().count);
  OutputNames names;  // fixed in input order before the work is spread over threads
  std::vector<std::string> stems;
  for (const std::string& f : files) stems.push_back(names.claim(f));
  const unsigned threads = job.sequence ? 1u : shell.threads();
  if (job.sequence && shell.threads() > 1 && !shell.quiet())
    shell.note("--sequence: processing the inputs one after another");

  std::vector<GroundOutcome> outcomes(files.size());
  const auto progress = shell.progress(files.size());
  runOrdered(
      files.size(), threads,
      [&](std::size_t i) {
        outcomes[i] = segmentFile(files[i], stems[i], job);
        return shell.json() ? io::toJsonLine(toJson(outcomes[i])) : toLine(outcomes[i]);
      },
      [&](std::size_t i, const std::string& line) {
        progress->clear();
        if (outcomes[i].result.status == Status::Error) {
          shell.markFailed();
          (shell.json() ? std::cout : std::cerr)
              << (shell.json() ? "" : std::string(kTool) + ": ") << line << "\n";
        } else {
          std::cout << line << "\n";
        }
        outcomes[i] = GroundOutcome();  // printed: release it
      },
      [&](std::size_t done) { progress->update(done); });
  progress->clear();
  std::cout.flush();
  return shell.exitCode();
}
}  // namespace

int main(int argc, char** argv) {
  return runGuarded(kTool, [&] { return runGround(argc, argv); });
}
