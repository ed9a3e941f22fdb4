// pcl_terrain_ground: the ground of whole scans (360-degree LiDAR, survey clouds, RGB-D frames)
// with pcl_terrain::HoughGroundSegmentation: per-point labels, ground / non-ground clouds,
// traversability grid. Thin by design: parse options, expand inputs, segment each file (in parallel
// if asked), print in input order. Exit 0 all good, 1 some input failed (each named with its
// reason), 2 usage error.
#include "ground_format.h"
#include "ground_job.h"
#include "ground_outputs_las.h"
#include "ground_png.h"
#include "map_output.h"

#include <pcl_terrain/common/cloud_io.h>
#include <pcl_terrain/common/geotiff_writer.h>
#include <pcl_terrain/apps/batch_runner.h>
#include <pcl_terrain/options/ground_options.h>
#include <pcl_terrain/options/terrain_options.h>
#include <pcl_terrain/apps/tool_shell.h>
#include <pcl_terrain/common/input_files.h>
#include <pcl_terrain/common/json_lines.h>
#include <pcl_terrain/ground/ground_record.h>

#include <CLI/CLI.hpp>

#include <pcl/console/print.h>

#include <Eigen/Geometry>

#include <filesystem>
#include <iostream>

using namespace pcl_terrain;
using namespace pcl_terrain::apps;

namespace {
constexpr const char* kTool = "pcl_terrain_ground";
// The opening of --help: what the tool does and in which frames.
constexpr const char* kDescription = R"(
Segments the ground of whole scans, 360-degree LiDAR sweeps, georeferenced survey clouds or
RGB-D frames, with cell-wise plane Hough votes around the sensor (docs/GROUND.md). Inputs are
in the sensor frame (x forward, y left, z up, metres; --camera-frame for x right, y down, z
forward); grids are in the robot frame (levelled, the ground under the sensor at z = 0).
Coordinates beyond 1e4 m (UTM, ECEF-like) are re-centred in double precision, beyond 1e7 m
refused.)";
// What one --json record holds.
constexpr const char* kJsonHelp =
    "one ground/1 record per input (points, ground_points, cells, passable_cells, time_ms; "
    "docs/GROUND.md)";

bool makeDirectory(const std::string& dir, std::string& error) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (!ec && std::filesystem::is_directory(dir)) return true;
  error = "cannot create directory '" + dir + "'" + (ec ? ": " + ec.message() : std::string());
  return false;
}

int runGround(int argc, char** argv) {
  ToolShell shell(kTool, kDescription, kGroundSchema, kJsonHelp);
  CLI::App& app = shell.app();
  std::vector<std::string> inputs;
  bool no_png = false;
  GroundJob job;
  shell.addBatchInputs(inputs);
  options::GroundOptions ground_options;
  options::addGroundOptions(app, ground_options);
  app.add_option("--labels", job.labels_dir,
                 "Write DIR/<name>.labels.pcd per input: pcl::PointXYZL in the input's order and "
                 "layout, label 1 "
                 "ground, 0 the rest; repeated names get _2, _3, ... A re-centred (georeferenced) "
                 "input's --labels, --split and --grid carry float64 x y z in its own coordinates")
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
  std::string nonground_class = "keep";
  app.add_option("--classified", job.classified_dir,
                 "Write DIR/<name>.las per LAS input: the input byte for byte but the classes, 2 "
                 "(ground) on the ground points (other inputs: an error for that file)")
      ->type_name("DIR");
  app.add_option("--nonground-class", nonground_class,
                 "With --classified, the class of the other points: keep (their own) or 0-31, "
                 "e.g. 1 (unclassified)")
      ->type_name("keep|N")
      ->capture_default_str();
  app.add_option("--dtm", job.dtm_dir,
                 "Write DIR/<name>.dtm.tif: a GeoTIFF of the ground height (Float32, NaN nodata "
                 "where no ground point is within 3 cells), north up, in the input's coordinates "
                 "and the CRS of a LAS input (needs GDAL)")
      ->type_name("DIR");
  app.add_option("--dtm-resolution", job.dtm_resolution, "With --dtm, the cell size [m]")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_flag("--sequence", job.sequence,
               "The inputs are one sensor's scans in time order: cell planes carry over as priors "
               "(processed one "
               "after another, whatever --threads says)");
  MapOptions map_options;
  addMapOptions(app, map_options);
  if (const std::optional<int> exit_code = shell.parse(argc, argv)) return *exit_code;

  try {
    job.settings = ground_options.toSettings(app);
    job.settings.use_priors = job.sequence;
    job.nonground_class = parseNongroundClass(nonground_class);
  } catch (const std::invalid_argument& e) {
    return shell.usageError(e.what());
  }
  if (!job.dtm_dir.empty() && !io::geoTiffWriterAvailable())
    return shell.usageError("--dtm: built without GDAL (install libgdal-dev)");
  job.grid_png = !job.grid_dir.empty() && !no_png && gridPngAvailable();
  for (const std::string* dir :
       {&job.labels_dir, &job.split_dir, &job.grid_dir, &job.classified_dir, &job.dtm_dir}) {
    std::string error;
    if (!dir->empty() && !makeDirectory(*dir, error)) return shell.usageError(error);
  }
  // The library reports bad data through results; PCL's own console chatter would duplicate it.
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);

  const io::InputList list = io::expandInputs(inputs, io::cloudExtensions());
  shell.reportInputErrors(list);
  const std::vector<std::string> files =
      io::shard(list.files, shell.shard().index, shell.shard().count);
  OutputNames names;  // fixed in input order before the work is spread over threads
  std::vector<std::string> stems;
  for (const std::string& f : files) stems.push_back(names.claim(f));
  if (!map_options.dir.empty()) {
    std::string error;
    if (!makeDirectory(map_options.dir, error)) return shell.usageError(error);
    if (shell.threads() > 1 && !shell.quiet())
      shell.note("--map: processing the inputs one after another (one drive)");
    return runMap(files, stems, job, map_options, shell);
  }
  const unsigned threads = job.sequence ? 1u : shell.threads();
  if (job.sequence && shell.threads() > 1 && !shell.quiet())
    shell.note("--sequence: processing the inputs one after another");

  // Nothing of an input outlives its line: an outcome kept per input (even emptied, its strings
  // kept their buffers) grew the heap by about 1.4 KB per input over long batches (issue 30).
  runBatch(shell, files.size(), threads, [&](std::size_t i) {
    const GroundOutcome outcome = segmentFile(files[i], stems[i], job);
    return BatchLine{shell.json() ? io::toJsonLine(toJson(outcome)) : toLine(outcome),
                     outcome.result.status == Status::Error};
  });
  return shell.exitCode();
}
}  // namespace

int main(int argc, char** argv) {
  return runGuarded(kTool, [&] { return runGround(argc, argv); });
}
