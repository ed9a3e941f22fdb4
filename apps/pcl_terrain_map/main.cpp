// pcl_terrain_map: a drive over a stepfield, frame by frame (seed 003, III B-C): blocks, the block
// map and the robot's motion, the block features around the robot and the driving action the
// Ripple-Down Rules give, with the rules that fired; --train grows the rules from an operator's
// corrections. Thin: options, side files and printing here; the chain is
// pcl_terrain::DrivingSession. Exit 0 all good, 1 a frame or a correction failed (each named), 2
// usage or configuration error (options, detector, rule, attitude or train file).
#include "frame_report.h"
#include "map_output.h"
#include "operator_files.h"

#include <pcl_terrain/apps/printable_text.h>
#include <pcl_terrain/options/stepfield_options.h>
#include <pcl_terrain/apps/tool_shell.h>
#include <pcl_terrain/common/atomic_write.h>
#include <pcl_terrain/common/angles.h>
#include <pcl_terrain/common/cloud_io.h>
#include <pcl_terrain/common/input_files.h>
#include <pcl_terrain/driving/condition_text.h>
#include <pcl_terrain/driving/driving_data.h>
#include <pcl_terrain/driving/driving_errors.h>
#include <pcl_terrain/driving/driving_session.h>

#include <CLI/CLI.hpp>

#include <pcl/console/print.h>

#include <iostream>

using namespace pcl_terrain;
using namespace pcl_terrain::apps;

namespace {
constexpr const char* kTool = "pcl_terrain_map";
// The opening of --help: what the tool does and in which frames.
constexpr const char* kDescription = R"(
Runs a sequence of range frames of a stepfield (a directory in name order, or files in the order
given) through the block terrain model, the block map (motion between frames by brute-force block
matching, the map merged with per-block confidence, including the ground under the robot), the block
feature detectors and Ripple-Down Rules for the driving action (Kadous et al., seed 003). Frames are
in the sensor frame (x forward, y left, z up, metres). Prints per frame the motion, the features
present and the action with the rules that fired.)";
// What one --json record holds.
constexpr const char* kJsonHelp =
    "one object per frame (motion, pose, features, action, rule path, training)";

// The operator's correction for one frame through the session; the conditions as typed, errors
// named with the train file's line (the rules are unchanged when it fails).
RuleCorrection trainFrame(DrivingSession& session, const DrivingFrame& frame,
                          const OperatorAction& correct, const std::string& file) {
  const std::string where = "train file line " + std::to_string(correct.line) + ": ";
  std::vector<RdrCondition> conditions;
  try {
    for (const std::string& text : correct.conditions) conditions.push_back(parseCondition(text));
  } catch (const std::invalid_argument& e) {
    RuleCorrection t;
    t.expected = correct.action;
    t.corrected = frame.inference.conclusion != correct.action;
    t.checked_against = frame.inference.concluding_rule;
    t.error = where + e.what();
    return t;
  }
  RuleCorrection t = session.train(frame, correct.action, conditions, file);
  if (!t.error.empty()) t.error = where + t.error;
  return t;
}

int runMap(int argc, char** argv) {
  ToolShell shell(kTool, kDescription, kMapSchema, kJsonHelp);
  CLI::App& app = shell.app();
  std::vector<std::string> inputs;
  bool print_rules = false;
  std::string detectors_path = drivingDataPath("detectors.json");
  std::string rules_path = drivingDataPath("rules_seed_example.json");
  std::string default_action, attitude_path, train_path, save_rules_path, odometry_path, map_dir;
  std::vector<double> levels = HeightLevels().levels();
  options::BlockExtractionOptions extraction;
  // Defaults are the library's, so the tool and a DrivingSession in user code agree.
  DrivingSessionSettings settings;
  BlockTerrainMapSettings& map_settings = settings.map;
  std::vector<double> motion_cost{settings.motion_cost_per_metre, settings.motion_cost_per_radian};
  std::vector<double> odometry_cost{settings.odometry_cost_per_metre,
                                    settings.odometry_cost_per_radian};
  shell.addCloudInputs(inputs, "frames");
  auto* rules_opt = app.add_option(
      "--rules", rules_path, "Rule file (JSON, docs/DRIVING.md); default: the seed's example tree");
  auto* default_action_opt = app.add_option("--default-action", default_action,
                                            "Start from an empty tree whose default rule concludes "
                                            "this action, instead of --rules")
                                 ->excludes(rules_opt);
  app.add_option("--detectors", detectors_path,
                 "Block feature detector file (JSON, docs/DRIVING.md); default: the shipped set");
  app.add_option(
      "--attitude", attitude_path,
      "Robot attitude per frame, JSON Lines {\"file\", \"roll_deg\", \"pitch_deg\"} "
      "[deg], positive roll = left side up, positive pitch = nose down (REP-103): added to the "
      "sensor's mount angles for levelling and given to the rules as roll_deg, "
      "pitch_deg (default 0)");
  app.add_option("--odometry", odometry_path,
                 "The robot's own motion per frame, JSON Lines {\"file\", \"dx\", \"dy\" [m], "
                 "\"dyaw_deg\" [deg]} since the "
                 "previous frame, in its robot frame: replaces the amount-of-motion prior of that "
                 "frame's match by the "
                 "distance to this prediction (--odometry-cost)");
  app.add_option("--odometry-cost", odometry_cost,
                 "Penalty per metre and per radian of distance to the odometry's prediction, "
                 "M_PER_M,M_PER_RAD [m/m, m/rad]")
      ->delimiter(',')
      ->expected(2)
      ->allow_extra_args(false)
      ->capture_default_str();
  app.add_option("--train", train_path,
                 "Operator's correct actions, JSON Lines {\"file\", \"action\", optional "
                 "\"conditions\": [\"feature\", "
                 "\"not feature\", \"pitch_deg > 10\"]}: where the rules conclude otherwise, a "
                 "rule is added (without "
                 "conditions: the first of the difference list against the cornerstone) and the "
                 "grown rules are saved");
  app.add_option("--save-rules", save_rules_path,
                 "Where --train writes the grown rules (default: the --rules file); written once, "
                 "at the end, through a "
                 "temporary file");
  app.add_flag("--print-rules", print_rules,
               "Print the final rule tree in the seed's IF / EXCEPT / ELSE layout");
  app.add_option("--map", map_dir,
                 "Write the merged block map at the end: DIR/map.pcd (block centres in the map "
                 "frame, z = height, with "
                 "height, level, confidence, observations, last_seen fields) and, with the viz "
                 "module, DIR/map.png "
                 "(top view with the robot's path)")
      ->type_name("DIR");
  options::addLevelsOption(app, levels, "the map files");
  options::addBlockExtractionOptions(app, extraction);
  // Defaults shown from the bound values (the library's), not retyped.
  app.add_option("--max-score", map_settings.max_score, "Largest match score accepted [m]")
      ->capture_default_str();
  app.add_option("--min-margin", map_settings.min_margin,
                 "Smallest cost margin to the second best placement accepted [m]")
      ->capture_default_str();
  app.add_option("--agreement-tolerance", map_settings.agreement_tolerance,
                 "A block observation within this of the map height agrees with it [m]")
      ->capture_default_str();
  app.add_option(
         "--match-radius", map_settings.match_radius,
         "Only map blocks within this of the last known pose are matched [m]; 0 = the whole map")
      ->capture_default_str();
  app.add_option("--min-overlap", settings.min_overlap,
                 "Fewest blocks a placement must share with the map")
      ->capture_default_str();
  app.add_option("--motion-cost", motion_cost,
                 "The seed's motion weighting: penalty per metre and per radian of implied motion, "
                 "M_PER_M,M_PER_RAD "
                 "[m/m, m/rad]")
      ->delimiter(',')
      ->expected(2)
      ->allow_extra_args(false)
      ->capture_default_str();
  if (const std::optional<int> exit_code = shell.parse(argc, argv)) return *exit_code;
  const bool rules_given = rules_opt->count() > 0;
  if (default_action_opt->count() > 0 &&
      default_action.find_first_not_of(" \t") == std::string::npos)
    return shell.usageError("--default-action: the action must not be empty");
  if (!train_path.empty() && save_rules_path.empty()) {
    if (!rules_given)
      return shell.usageError(
          "--train needs --save-rules FILE (or an explicit --rules FILE to grow)");
    save_rules_path = rules_path;
  }
  if (!save_rules_path.empty() && train_path.empty())
    return shell.usageError("--save-rules is only used with --train");
  // Before the frames and the training: a bad destination must not cost the trained rules.
  if (std::string error; !save_rules_path.empty() && !io::checkOutputFile(save_rules_path, error))
    return shell.usageError("--save-rules " + save_rules_path + ": " + error);
  try {
    settings.extraction = options::toBlockExtractionSettings(extraction);
    settings.motion_cost_per_metre = motion_cost[0];
    settings.motion_cost_per_radian = motion_cost[1];
    settings.odometry_cost_per_metre = odometry_cost[0];
    settings.odometry_cost_per_radian = odometry_cost[1];
    settings.validate();  // the library's one check; its message names the setting
  } catch (const std::invalid_argument& e) {
    return shell.usageError(e.what());
  }

  // Configuration files: any error stops the run before a frame is read.
  DetectorSet detectors;
  std::optional<RippleDownRules> rules;
  SideEntries<FrameAttitude> attitudes;
  SideEntries<FrameOdometry> odometries;
  SideEntries<OperatorAction> corrections;
  try {
    detectors = DetectorSet::load(detectors_path);
    if (!default_action.empty()) {
      rules.emplace(default_action);
      rules->setVocabulary(detectors.vocabulary());
    } else {
      rules.emplace(RippleDownRules::load(rules_path, detectors.vocabulary()));
    }
    if (!attitude_path.empty()) attitudes = {attitude_path, readAttitudeFile(attitude_path)};
    if (!odometry_path.empty()) odometries = {odometry_path, readOdometryFile(odometry_path)};
    if (!train_path.empty()) corrections = {train_path, readTrainFile(train_path)};
  } catch (const UnknownFeatureError& e) {
    shell.note((default_action.empty() ? rules_path + ": " : std::string()) + e.what() +
               " (detectors: " + detectors_path + ")");
    return 2;
  } catch (const std::exception& e) {  // DrivingFileError, side-file errors, impossible values
    shell.note(e.what());
    return 2;
  }
  HeightLevels height_levels;
  try {
    height_levels = options::toHeightLevels(levels);
  } catch (const std::invalid_argument& e) {
    return shell.usageError(e.what());
  }
  DrivingSession session(settings, std::move(detectors), std::move(*rules));
  std::vector<Eigen::Vector3d>
      path;  // the robot's pose per frame in the map frame: x, y [m], yaw [rad]
  // Results carry the reasons; PCL's own console chatter would duplicate them.
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);

  const io::InputList list = io::expandInputs(inputs, io::cloudExtensions());
  shell.reportInputErrors(list);
  const auto progress = shell.progress(list.files.size());
  for (std::size_t i = 0; i < list.files.size(); ++i) {
    const std::string& file = list.files[i];
    const std::optional<OperatorAction> correct = corrections.take(file);
    const FrameAttitude attitude = attitudes.take(file).value_or(FrameAttitude{});
    const std::optional<FrameOdometry> odometry = odometries.take(file);
    progress->clear();
    auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    std::string error;
    if (!io::loadFrameCloud(file, *cloud, error)) {
      shell.reportFailure(file, error);  // the map is unchanged and no action is given
      progress->update(i + 1);
      continue;
    }
    std::optional<PlanarPose> motion;
    if (odometry) motion = PlanarPose{odometry->dx, odometry->dy, deg2rad(odometry->dyaw_deg)};
    const DrivingFrame frame = session.process(
        cloud, RobotAttitude{deg2rad(attitude.roll_deg), deg2rad(attitude.pitch_deg)}, motion);
    if (frame.update.motion_known || frame.update.status == MapUpdateStatus::Initialised)
      path.emplace_back(frame.update.pose.x, frame.update.pose.y, frame.update.pose.yaw);
    std::optional<RuleCorrection> training;
    if (correct) {
      training = trainFrame(session, frame, *correct, file);
      if (!training->error.empty()) shell.markFailed();
    }
    if (shell.json()) {
      shell.emit(toMapRecord(file, frame, map_settings, training));
    } else {
      std::cout << printableLine(toLine(file, frame, map_settings, training)) << "\n";
    }
    progress->update(i + 1);
  }
  progress->clear();
  // A side-file entry that names no frame of the sequence is a typo or a wrong folder: say so.
  if (attitudes.reportUntaken(kTool)) shell.markFailed();
  if (odometries.reportUntaken(kTool)) shell.markFailed();
  if (corrections.reportUntaken(kTool)) shell.markFailed();
  if (!train_path.empty()) {
    try {
      session.rules().save(save_rules_path);
    } catch (const std::exception& e) {
      shell.note(e.what());
      shell.markFailed();
    }
  }
  if (!map_dir.empty()) {
    std::vector<std::string> written;
    std::string error;
    if (!writeMapFiles(session.map(), height_levels, path, map_dir, written, error)) {
      shell.note("--map " + map_dir + ": " + error);
      shell.markFailed();
    } else if (!shell.quiet() && !shell.json()) {
      for (const std::string& f : written) std::cout << "map: " << printableLine(f) << "\n";
    }
  }
  if (print_rules) std::cout << session.rules().toText();
  std::cout.flush();
  return shell.exitCode();
}
}  // namespace

int main(int argc, char** argv) {
  return runGuarded(kTool, [&] { return runMap(argc, argv); });
}
