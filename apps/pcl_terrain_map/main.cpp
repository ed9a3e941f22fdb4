// pcl_terrain_map: a drive over a stepfield, frame by frame (seed 003, III B-C): blocks, the block
// map and the robot's motion, the block features around the robot and the driving action the
// Ripple-Down Rules give, with the rules that fired; --train grows the rules from an operator's
// corrections. Exit 0 all good, 1 a frame or a correction failed (each named), 2 usage or
// configuration error (options, detector, rule, attitude or train file).
#include "condition_text.h"
#include "frame_report.h"
#include "map_session.h"
#include "operator_files.h"

#include <pcl_terrain/apps/stepfield_options.h>
#include <pcl_terrain/apps/tool_main.h>
#include <pcl_terrain/common/input_files.h>
#include <pcl_terrain/driving/driving_data.h>

#include <pcl/console/print.h>

#include <CLI/CLI.hpp>

#include <cmath>
#include <iostream>
#include <map>
#include <sstream>
#include <utility>

using namespace pcl_terrain;
using namespace pcl_terrain::apps;

namespace {
constexpr const char* kTool = "pcl_terrain_map";

// Shortest text that reads back as `v` (for defaults shown in --help).
std::string formatNumber(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// "M_PER_M,M_PER_RAD": the two penalties of a motion prior, >= 0 [m/m, m/rad]; throws
// std::invalid_argument naming the option.
std::pair<double, double> parseCosts(const std::string& text, const std::string& option) {
  const std::vector<double> v = parseNumberList(text, option);
  if (v.size() != 2 || v[0] < 0 || v[1] < 0)
    throw std::invalid_argument(option + ": expected two numbers >= 0, M_PER_M,M_PER_RAD");
  return {v[0], v[1]};
}

int configError(const std::string& message) {
  std::cerr << kTool << ": " << message << "\n";
  return 2;
}

// The operator's correction for one frame, applied to the rules (which are unchanged if it fails).
TrainingOutcome train(RippleDownRules& rules, const FrameReport& frame, const OperatorAction& correct,
                      std::map<int, std::string>& cornerstone_frames) {
  TrainingOutcome t;
  t.expected = correct.action;
  if (frame.inference.conclusion == correct.action) return t;
  t.corrected = true;
  t.checked_against = frame.inference.concluding_rule;
  if (auto it = cornerstone_frames.find(t.checked_against); it != cornerstone_frames.end()) t.cornerstone_from = it->second;
  const std::string where = "train file line " + std::to_string(correct.line) + ": ";
  try {
    std::vector<RdrCondition> conditions;
    for (const std::string& text : correct.conditions) conditions.push_back(parseCondition(text));
    if (conditions.empty()) {
      // No conditions given: the scripted operator takes the first candidate of the difference list.
      const std::vector<RdrCondition> candidates = rules.candidateConditions(frame.rule_case);
      if (candidates.empty())
        throw RuleRejectedError("no condition tells this frame from the cornerstone of rule " +
                                std::to_string(t.checked_against) + "; give \"conditions\" or a new detector");
      conditions.push_back(candidates.front());
    }
    const int id = rules.addRule(frame.rule_case, correct.action, conditions);
    const RdrRule& rule = rules.rule(id);
    t.rule_added = id;
    t.rule_text = "IF " + conditionsToString(rule.conditions) + " THEN " + rule.conclusion;
    t.attached_to = rule.parent;
    t.branch = rules.rule(rule.parent).except_child == id ? "except" : "if_not";
    cornerstone_frames[id] = frame.file;
  } catch (const std::invalid_argument& e) {  // RuleRejectedError, UnknownFeatureError, a bad condition
    t.error = where + e.what();
  }
  return t;
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Runs a sequence of range frames of a stepfield (a directory in name order, or files in the order given)\n"
      "through the block terrain model, the block map (motion between frames by brute-force block matching, the\n"
      "map merged with per-block confidence, including the ground under the robot), the block feature detectors\n"
      "and Ripple-Down Rules for the driving action (Kadous et al., seed 003). Frames are in the sensor frame\n"
      "(x forward, y left, z up, metres). Prints per frame the motion, the features present and the action with\n"
      "the rules that fired.",
      kTool};
  std::vector<std::string> inputs;
  bool json = false, print_rules = false;
  std::string detectors_path = drivingDataPath("detectors.json");
  std::string rules_path = drivingDataPath("rules_seed_example.json");
  std::string default_action, attitude_path, train_path, save_rules_path, odometry_path;
  BlockExtractionOptions extraction;
  BlockTerrainMapSettings map_settings;
  // Defaults are the library's, so the tool and a BlockTerrainMap in user code agree.
  std::size_t min_overlap = BlockMatcher().getMinOverlap();
  std::string motion_cost_text = formatNumber(kDefaultMotionCostPerMetre) + "," + formatNumber(kDefaultMotionCostPerRadian);
  std::string odometry_cost_text = "0.01,0.01";
  app.add_option("inputs", inputs, "PCD, PLY, KITTI .bin or NumPy .npy frames, or directories (searched recursively, in name order)")
      ->required();
  app.add_flag("--json", json, "Print one JSON object per frame (JSON Lines) instead of readable lines");
  auto* rules_opt = app.add_option("--rules", rules_path, "Rule file (JSON, docs/DRIVING.md); default: the seed's example tree");
  auto* default_action_opt = app.add_option("--default-action", default_action,
                 "Start from an empty tree whose default rule concludes this action, instead of --rules")
      ->excludes(rules_opt);
  app.add_option("--detectors", detectors_path, "Block feature detector file (JSON, docs/DRIVING.md); default: the shipped set");
  app.add_option("--attitude", attitude_path,
                 "Robot attitude per frame, JSON Lines {\"file\", \"roll_deg\", \"pitch_deg\"} [deg]: added to the "
                 "sensor's mount angles for levelling and given to the rules as roll_deg, pitch_deg (default 0)");
  app.add_option("--odometry", odometry_path,
                 "The robot's own motion per frame, JSON Lines {\"file\", \"dx\", \"dy\" [m], \"dyaw_deg\" [deg]} since the "
                 "previous frame, in its robot frame: replaces the amount-of-motion prior of that frame's match by the "
                 "distance to this prediction (--odometry-cost)");
  app.add_option("--odometry-cost", odometry_cost_text,
                 "Penalty per metre and per radian of distance to the odometry's prediction, M_PER_M,M_PER_RAD [m/m, m/rad]")
      ->capture_default_str();
  app.add_option("--train", train_path,
                 "Operator's correct actions, JSON Lines {\"file\", \"action\", optional \"conditions\": [\"feature\", "
                 "\"not feature\", \"pitch_deg > 10\"]}: where the rules conclude otherwise, a rule is added (without "
                 "conditions: the first of the difference list against the cornerstone) and the grown rules are saved");
  app.add_option("--save-rules", save_rules_path,
                 "Where --train writes the grown rules (default: the --rules file); written once, at the end, through a "
                 "temporary file");
  app.add_flag("--print-rules", print_rules, "Print the final rule tree in the seed's IF / EXCEPT / ELSE layout");
  addBlockExtractionOptions(app, extraction);
  // Defaults shown from the bound values (the library's), not retyped.
  app.add_option("--max-score", map_settings.max_score, "Largest match score accepted [m]")->capture_default_str();
  app.add_option("--min-margin", map_settings.min_margin, "Smallest cost margin to the second best placement accepted [m]")
      ->capture_default_str();
  app.add_option("--agreement-tolerance", map_settings.agreement_tolerance,
                 "A block observation within this of the map height agrees with it [m]")
      ->capture_default_str();
  app.add_option("--match-radius", map_settings.match_radius,
                 "Only map blocks within this of the last known pose are matched [m]; 0 = the whole map")
      ->capture_default_str();
  app.add_option("--min-overlap", min_overlap, "Fewest blocks a placement must share with the map")->capture_default_str();
  app.add_option("--motion-cost", motion_cost_text,
                 "The seed's motion weighting: penalty per metre and per radian of implied motion, M_PER_M,M_PER_RAD "
                 "[m/m, m/rad]")
      ->capture_default_str();
  if (const std::optional<int> exit_code = parseCommandLine(app, argc, argv)) return *exit_code;
  const bool rules_given = rules_opt->count() > 0;
  if (default_action_opt->count() > 0 && default_action.find_first_not_of(" \t") == std::string::npos)
    return usageError(kTool, "--default-action: the action must not be empty");
  if (!train_path.empty() && save_rules_path.empty()) {
    if (!rules_given) return usageError(kTool, "--train needs --save-rules FILE (or an explicit --rules FILE to grow)");
    save_rules_path = rules_path;
  }
  if (!save_rules_path.empty() && train_path.empty()) return usageError(kTool, "--save-rules is only used with --train");
  BlockExtractionSettings settings;
  std::pair<double, double> motion_cost, odometry_cost;
  try {
    settings = toBlockExtractionSettings(extraction);
    motion_cost = parseCosts(motion_cost_text, "--motion-cost");
    odometry_cost = parseCosts(odometry_cost_text, "--odometry-cost");
    if (min_overlap < 1) throw std::invalid_argument("--min-overlap must be >= 1");
    for (const auto& [name, value] : {std::pair<const char*, double>{"--max-score", map_settings.max_score},
                                      {"--min-margin", map_settings.min_margin},
                                      {"--agreement-tolerance", map_settings.agreement_tolerance},
                                      {"--match-radius", map_settings.match_radius}})
      if (!(value >= 0) || !std::isfinite(value)) throw std::invalid_argument(std::string(name) + " must be finite and >= 0");
  } catch (const std::invalid_argument& e) {
    return usageError(kTool, e.what());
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
    return configError((default_action.empty() ? rules_path + ": " : std::string()) + e.what() +
                       " (detectors: " + detectors_path + ")");
  } catch (const std::exception& e) {  // DrivingFileError, side-file errors, impossible values
    return configError(e.what());
  }

  std::optional<MapSession> session;
  try {
    session.emplace(settings, map_settings, detectors, *rules);
    session->matcher().setMinOverlap(min_overlap);
    session->setPriors(amountOfMotionPrior(motion_cost.first, motion_cost.second), odometry_cost.first,
                       odometry_cost.second);
  } catch (const std::invalid_argument& e) {
    return usageError(kTool, e.what());
  }
  // Results carry the reasons; PCL's own console chatter would duplicate them.
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);

  const io::InputList list = io::expandInputs(inputs, {".pcd", ".ply", ".bin", ".npy"});
  bool failed = reportInputErrors(list, json, kTool);
  std::map<int, std::string> cornerstone_frames;
  for (const std::string& file : list.files) {
    const std::optional<OperatorAction> correct = corrections.take(file);
    const FrameReport report = session->process(file, attitudes.take(file).value_or(FrameAttitude{}), odometries.take(file));
    std::optional<TrainingOutcome> training;
    if (correct && report.status == "ok") {
      training = train(*rules, report, *correct, cornerstone_frames);
      failed |= !training->error.empty();
    }
    const bool error = report.status == "error";
    failed |= error;
    if (json) std::cout << toJson(report, map_settings, training).dump() << "\n";
    else (error ? std::cerr : std::cout) << (error ? std::string(kTool) + ": " : std::string())
                                         << toLine(report, map_settings, training) << "\n";
  }
  // A side-file entry that names no frame of the sequence is a typo or a wrong folder: say so.
  failed |= attitudes.reportUntaken(kTool);
  failed |= odometries.reportUntaken(kTool);
  failed |= corrections.reportUntaken(kTool);
  if (!train_path.empty()) {
    try {
      rules->save(save_rules_path);
    } catch (const std::exception& e) {
      std::cerr << kTool << ": " << e.what() << "\n";
      failed = true;
    }
  }
  if (print_rules) std::cout << rules->toText();
  std::cout.flush();
  return failed ? 1 : 0;
}
