#include <pcl_terrain/driving/driving_session.h>

#include <pcl_terrain/common/angles.h>
#include <pcl_terrain/driving/driving_errors.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

namespace pcl_terrain {

void DrivingSessionSettings::validate() const {
  extraction.validate();
  map.validate();
  if (min_overlap < 1) throw std::invalid_argument("driving session: min_overlap must be >= 1");
  for (double c : {motion_cost_per_metre, motion_cost_per_radian, odometry_cost_per_metre,
                   odometry_cost_per_radian})
    if (!std::isfinite(c) || c < 0.0)
      throw std::invalid_argument(
          "driving session: motion and odometry costs must be finite and >= 0 [m/m, m/rad]");
}

double motionQuality(const MapUpdate& update, const BlockTerrainMapSettings& settings) {
  switch (update.status) {
    case MapUpdateStatus::Initialised:
      return 1.0;
    case MapUpdateStatus::Merged:
      return settings.max_score > 0
                 ? std::clamp(1.0 - update.match.score / settings.max_score, 0.0, 1.0)
                 : 1.0;
    default:
      return 0.0;
  }
}

DrivingSession::DrivingSession(const DrivingSessionSettings& settings, DetectorSet detectors,
                               RippleDownRules rules)
    : settings_(settings),
      map_(settings.map),
      detectors_(std::move(detectors)),
      rules_(std::move(rules)) {
  settings_.validate();
  map_.matcher().setMinOverlap(settings_.min_overlap);
}

DrivingFrame DrivingSession::process(const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& cloud,
                                     const RobotAttitude& attitude,
                                     const std::optional<PlanarPose>& odometry) {
  DrivingFrame r;
  r.attitude = attitude;
  r.odometry = odometry;
  if (!cloud) {
    r.error = "no input cloud";
    return r;
  }
  const auto t0 = std::chrono::steady_clock::now();
  r.status = Status::Ok;
  r.points = cloud->size();

  // The robot's attitude tilts the mounted sensor further: level with mount + attitude.
  BlockExtractionSettings s = settings_.extraction;
  s.mount = s.mount.tilted(attitude.pitch, attitude.roll);
  const BlockExtraction ex = BlockTerrainExtractor(s).extract(cloud);
  r.extraction = ex.found() ? "ok" : ex.reason;

  // The map follows the strongest grid; blocks of other patches are left out of the match.
  std::vector<Block> blocks;
  if (ex.found())
    std::copy_if(ex.blocks.begin(), ex.blocks.end(), std::back_inserter(blocks),
                 [](const Block& b) { return b.grid == 0; });
  r.frame_blocks = blocks.size();
  // A motion model's estimate, where there is one, decides between equally good placements.
  map_.matcher().setPrior(
      odometry
          ? predictedMotionPrior(*odometry, settings_.odometry_cost_per_metre,
                                 settings_.odometry_cost_per_radian)
          : amountOfMotionPrior(settings_.motion_cost_per_metre, settings_.motion_cost_per_radian));
  r.update = map_.update(blocks, ex.found() ? ex.grids.front().pose : GridPose{}, 0);
  r.map_blocks = map_.size();

  // Features over the whole map around the robot, including the ground under it.
  const std::vector<MapBlock> around = map_.blocksInRobotFrame();
  std::vector<Block> map_blocks;
  std::vector<double> confidence;
  for (const MapBlock& m : around) {
    map_blocks.push_back(m.block);
    confidence.push_back(m.confidence);
  }
  r.features = detectors_.detect(map_blocks, settings_.extraction.grid_cell, &confidence);
  for (const BlockFeature& f : r.features) {
    r.trigger_centres.emplace_back();
    for (std::size_t i : f.blocks) r.trigger_centres.back().push_back(map_blocks[i].centre);
  }
  r.rule_case = DetectorSet::toCase(
      r.features, {{"roll_deg", rad2deg(attitude.roll)}, {"pitch_deg", rad2deg(attitude.pitch)}});
  r.inference = rules_.infer(r.rule_case);
  r.time_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

RuleCorrection DrivingSession::train(const DrivingFrame& frame, const std::string& action,
                                     const std::vector<RdrCondition>& given,
                                     const std::string& frame_name) {
  RuleCorrection t;
  t.expected = action;
  if (frame.status != Status::Ok || frame.inference.conclusion == action) return t;
  t.corrected = true;
  t.checked_against = frame.inference.concluding_rule;
  if (auto it = cornerstone_frames_.find(t.checked_against); it != cornerstone_frames_.end())
    t.cornerstone_from = it->second;
  try {
    std::vector<RdrCondition> conditions = given;
    if (conditions.empty()) {
      // No conditions given: the scripted operator takes the first candidate of the difference
      // list.
      const std::vector<RdrCondition> candidates = rules_.candidateConditions(frame.rule_case);
      if (candidates.empty())
        throw RuleRejectedError("no condition tells this frame from the cornerstone of rule " +
                                std::to_string(t.checked_against) +
                                "; give \"conditions\" or a new detector");
      conditions.push_back(candidates.front());
    }
    const int id = rules_.addRule(frame.rule_case, action, conditions);
    const RdrRule& rule = rules_.rule(id);
    t.rule_added = id;
    t.rule_text = "IF " + conditionsToString(rule.conditions) + " THEN " + rule.conclusion;
    t.attached_to = rule.parent;
    t.branch = rules_.rule(rule.parent).except_child == id ? "except" : "if_not";
    cornerstone_frames_[id] = frame_name;
  } catch (
      const std::invalid_argument& e) {  // RuleRejectedError, UnknownFeatureError, a bad condition
    t.error = e.what();
  }
  return t;
}

}  // namespace pcl_terrain
