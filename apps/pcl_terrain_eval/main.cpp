// pcl_terrain_eval: turn simulated ground truth plus classifier output into the seeds' tables.
#include "dem_report.h"
#include "manifest.h"
#include "methods.h"
#include "report.h"
#include "threshold_fit.h"

#include <pcl_terrain/apps/tool_shell.h>
#include <pcl_terrain/common/atomic_write.h>
#include <pcl_terrain/common/cloud_io.h>
#include <pcl_terrain/sim/random.h>

#include <CLI/CLI.hpp>

#include <pcl/console/print.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>

namespace {
constexpr const char* kTool = "pcl_terrain_eval";
// The opening of --help: what the tool does and in which frames.
constexpr const char* kDescription = R"(
Evaluate terrain classification on simulated datasets: seed 000 Tables 4/7/8, seed 001 Table 1,
confusion matrices, and for DEM snapshots (pcl_terrain_simulate --dem) drivability against the DEM
truth per preset with 95 % Wilson intervals and Table 1's layout per terrain kind. Prints the Markdown tables (or, with --json, the report as one JSON object).)";
// What one --json record holds.
constexpr const char* kJsonHelp =
    "the whole report (every table) as one eval/1 record instead of the Markdown tables";

// The train/test halves of --fit and --split: a hash of the manifest's file name, so stable
// whatever the order of the records or --every.
bool inTrainSplit(const std::string& file) {
  return pcl_terrain::sim::mix64(std::hash<std::string>{}(file)) % 2 == 0;
}

// The rover's world x in a DEM snapshot's sidecar (pose.x_m, pcl_terrain_simulate --dem); NaN if
// the sidecar is missing or has none.
double demPoseX(const std::string& cloud_path) {
  std::ifstream in(std::filesystem::path(cloud_path).replace_extension(".json"));
  const nlohmann::json side = nlohmann::json::parse(in, nullptr, false);
  if (side.is_discarded() || !side.contains("pose") || !side["pose"].contains("x_m") ||
      !side["pose"]["x_m"].is_number())
    return std::numeric_limits<double>::quiet_NaN();
  return side["pose"]["x_m"].get<double>();
}

std::string resolutionName(double r) {
  char b[32];
  std::snprintf(b, sizeof b, "hough@%g", r);
  return b;
}

int runEval(int argc, char** argv) {
  using namespace pcl_terrain;
  using namespace pcl_terrain::apps;
  ToolShell shell(kTool, kDescription, "eval/1", kJsonHelp);
  CLI::App& app = shell.app();
  std::vector<std::string> manifests;
  std::string results, json_path, csv_path, md_path, preset = "auto", split = "all";
  std::vector<double> resolutions = {45, 15, 9};
  bool run = false, no_baseline = false, fit = false, extensions = false;
  std::size_t every = 1;
  app.add_option("manifests", manifests,
                 "manifest.jsonl files written by pcl_terrain_simulate --dataset")
      ->required();
  app.add_option("--results", results,
                 "classifier JSON lines (pcl_terrain_classify --json) to evaluate");
  app.add_flag("--run", run,
               "run HoughPlaneClassifier (and the RANSAC baseline) on every snapshot");
  app.add_option("--angle-resolution", resolutions,
                 "--run: angular resolutions [deg], comma-separated")
      ->delimiter(',')
      ->allow_extra_args(false)
      ->capture_default_str();
  app.add_option("--preset", preset,
                 "--run: paper|planetary|extended|auto (auto: planetary for "
                 "regolith/rocks/crater_rim and DEM snapshots, else paper; DEM snapshots are also "
                 "run with all three for the DEM table; "
                 "extended: paper plus the obstacle check and ramps from the refined plane)")
      ->check(CLI::IsMember({"paper", "planetary", "extended", "auto"}))
      ->capture_default_str();
  app.add_flag("--extensions", extensions,
               "--run: add the departures from the seed (obstacle check, ramps from the refined "
               "plane) to any preset");
  HoughVariant variant;
  options::addDepartureOptions(app, variant.departures, "--run: ");
  std::vector<double> corridor;
  app.add_option(
         "--corridor", corridor,
         "--run: not in the seed: only points with robot-frame x in [NEAR, FAR] and |y| <= "
         "HALF_WIDTH vote, for the Hough presets and RANSAC alike: NEAR,FAR,HALF_WIDTH [m] "
         "(the DEM truth's corridor is 1,3,0.3); the DEM table names the presets "
         "'<preset>+corridor' and adds the corridor plane check ('plane': the least-squares "
         "plane of the corridor's points, obstacle if a point lies more than 0.2 m off it, "
         "a ramp up to 35 deg passable; at least 30 points)")
      ->delimiter(',')
      ->expected(3)
      ->allow_extra_args(false);
  app.add_flag("--corridor-fallback", variant.corridor_fallback,
               "--run, with --corridor: a snapshot whose corridor holds too few points (the "
               "preset's minimum; RANSAC: 100) is judged on the whole view instead of being "
               "excluded");
  app.add_flag("--no-baseline", no_baseline, "--run: skip the RANSAC-plane baseline");
  app.add_flag("--fit", fit,
               "--run: search t_m, t_h, t_n, t_p at the finest resolution on a train split (even "
               "hash), report the test split");
  app.add_option("--split", split,
                 "evaluate only this half of the snapshots (the --fit halves, by file hash): all, "
                 "train or test; "
                 "report the test half for settings chosen on the train half")
      ->check(CLI::IsMember({"all", "train", "test"}))
      ->capture_default_str();
  std::vector<double> pose_x_range;
  app.add_option("--pose-x-range", pose_x_range,
                 "evaluate only the DEM snapshots whose rover stood at world x in MIN,MAX [m] (the "
                 "sidecar's pose; a spatial split of the DEM); other snapshots are dropped")
      ->delimiter(',')
      ->expected(2)
      ->allow_extra_args(false);
  app.add_option("--every", every, "evaluate every k-th snapshot only (quick runs)")
      ->capture_default_str();
  app.add_option("--json-file", json_path, "also write the report as JSON to this file");
  app.add_option("--csv", csv_path, "write one row per snapshot and method to this file");
  app.add_option("--markdown", md_path, "write the Markdown tables to this file instead of stdout");
  if (const std::optional<int> exit_code = shell.parse(argc, argv)) return *exit_code;
  if (run == !results.empty())
    return shell.usageError("give exactly one of --run or --results FILE");
  variant.extensions = extensions;
  if (!corridor.empty()) {
    if (corridor.size() != 3 || !(corridor[0] < corridor[1]) || !(corridor[2] > 0) ||
        !std::isfinite(corridor[0]) || !std::isfinite(corridor[1]) || !std::isfinite(corridor[2]))
      return shell.usageError(
          "--corridor needs NEAR,FAR,HALF_WIDTH [m], finite, NEAR < FAR and "
          "HALF_WIDTH > 0");
    variant.corridor = RobotRegion{corridor[0], corridor[1], -corridor[2], corridor[2]};
  } else if (variant.corridor_fallback) {
    return shell.usageError("--corridor-fallback needs --corridor");
  }
  if (!pose_x_range.empty() && (pose_x_range.size() != 2 || !(pose_x_range[0] < pose_x_range[1])))
    return shell.usageError("--pose-x-range needs MIN,MAX [m] with MIN < MAX");
  if (every == 0 || resolutions.empty())
    return shell.usageError("--every must be >= 1 and --angle-resolution non-empty");
  for (double r : resolutions)
    if (!(r > 0 && r < 90))
      return shell.usageError("angle resolution " + std::to_string(r) + " deg outside (0, 90)");
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
  std::vector<InputError> errors;
  std::vector<Record> records;
  for (const auto& m : manifests) {
    auto part = readManifest(m, errors);
    for (std::size_t i = 0; i < part.size(); i += every)
      if (split == "all" || inTrainSplit(part[i].truth.file) == (split == "train")) {
        if (!pose_x_range.empty()) {
          const double x = demPoseX(part[i].truth.path);  // NaN (no pose): outside every range
          if (!(x >= pose_x_range[0] && x <= pose_x_range[1])) continue;
        }
        records.push_back(std::move(part[i]));
      }
  }
  ReportSpec spec;
  nlohmann::json fit_result;
  if (!results.empty()) {
    readClassifierResults(results, records, errors);
    spec.methods = {"given"};
    spec.drive_method = spec.fine_method = "given";
  } else {
    for (double r : resolutions) spec.methods.push_back(resolutionName(r));
    // The seed decides drivability at its coarsest setting (45 deg) and classes at its finest.
    spec.drive_method = resolutionName(*std::max_element(resolutions.begin(), resolutions.end()));
    spec.fine_method = resolutionName(*std::min_element(resolutions.begin(), resolutions.end()));
    if (!no_baseline) {
      spec.baseline = "ransac";
      spec.methods.push_back("ransac");
    }
    CorridorPlaneRule plane_rule;
    if (variant.corridor) {
      plane_rule.corridor = *variant.corridor;
      spec.methods.push_back("plane");
    }
    const auto progress = shell.progress(records.size());
    RansacRule rule;
    rule.corridor = variant.corridor;
    rule.corridor_fallback = variant.corridor_fallback;
    ThresholdFit fitter;
    const double finest = *std::min_element(resolutions.begin(), resolutions.end());
    for (std::size_t i = 0; i < records.size(); ++i) {
      Record& r = records[i];
      auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
      std::string error;
      progress->update(i + 1);
      Eigen::Vector3d offset;  // re-centring of georeferenced input
      if (!io::loadCheckedCloud(r.truth.path, *cloud, offset, error)) {
        errors.push_back({r.truth.path, "cannot load the snapshot: " + error});
        continue;
      }
      // The DEM snapshots are seed 001's planetary setting on a real surface (docs/DEM.md).
      const bool planetary = r.truth.scene == "regolith" || r.truth.scene == "rocks" ||
                             r.truth.scene == "crater_rim" || isDemRecord(r);
      const std::string p = preset == "auto" ? (planetary ? "planetary" : "paper") : preset;
      for (double res : resolutions)
        r.predictions[resolutionName(res)] = runHough(cloud, r.truth, p, res, variant);
      if (isDemRecord(r))  // every preset, for the DEM table
        for (double res : resolutions)
          for (const auto& dp : demPresets())
            r.predictions[demMethodKey(resolutionName(res), dp)] =
                runHough(cloud, r.truth, dp, res, variant);
      if (!no_baseline) r.predictions["ransac"] = runRansac(cloud, r.truth, rule);
      if (variant.corridor) r.predictions["plane"] = runCorridorPlane(cloud, r.truth, plane_rule);
      if (fit) fitter.add(cloud, r.truth, p, finest, variant, inTrainSplit(r.truth.file));
    }
    progress->clear();
    if (fit) fit_result = fitter.result();
  }
  auto report = buildReport(records, spec);
  if (!fit_result.is_null()) report["fit"] = fit_result;
  if (run) {
    std::vector<std::string> hough;
    for (double r : resolutions) hough.push_back(resolutionName(r));
    const nlohmann::json dem =
        demReport(records, hough, !no_baseline, variant.corridor ? "+corridor" : "",
                  variant.corridor.has_value());
    if (!dem.empty()) report["dem"] = dem;
  }
  // Every file through a temporary and a rename: an interrupted run never leaves half a report.
  const auto write = [&](const std::string& path, const std::string& text) {
    std::string error;
    if (!io::writeTextAtomically(path, text, error))
      errors.push_back({path, "cannot write (" + error + ")"});
  };
  const std::string md =
      toMarkdown(report) +
      (report.contains("dem") ? demMarkdown(report["dem"], spec.fine_method) : std::string());
  if (!md_path.empty()) write(md_path, md);
  if (!json_path.empty())
    write(json_path, report.dump(1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
  if (!csv_path.empty()) write(csv_path, toCsv(records, spec));
  // Failures first, each its own record, then the report: a reader that stops at the report has
  // seen every failure, and the report's "ok" is never followed by an error about the same run.
  for (const auto& e : errors) shell.reportFailure(e.file, e.reason);
  if (shell.json()) {
    nlohmann::json record = shell.record();
    record["status"] = "ok";  // the failures, if any, came before as their own records
    record.update(report);
    shell.emit(record);
  } else if (md_path.empty()) {
    std::cout << md;
  }
  return shell.exitCode();
}
}  // namespace

int main(int argc, char** argv) {
  return pcl_terrain::apps::runGuarded(kTool, [&] { return runEval(argc, argv); });
}
