#include "pcl_terrain/driving/map_record.h"

#include <pcl_terrain/common/angles.h>
#include <pcl_terrain/common/json_lines.h>

#include <cmath>

namespace pcl_terrain {

namespace {
using io::sixDecimals;  // figures read the same on every run and machine
}  // namespace

std::vector<std::string> presentFeatureNames(const DrivingFrame& r) {
  std::vector<std::string> names;
  for (const BlockFeature& f : r.features)
    if (f.present) names.push_back(f.name);
  return names;
}

nlohmann::json toMapRecord(const std::string& file, const DrivingFrame& r,
                           const BlockTerrainMapSettings& map_settings,
                           const std::optional<RuleCorrection>& training) {
  nlohmann::json j = io::fileRecord(kMapSchema, file, toString(r.status));
  if (r.status != Status::Ok) {
    j["error"] = r.error;
    return j;
  }
  const MapUpdate& u = r.update;
  j["points"] = r.points;
  j["grid"] = r.extraction;
  j["blocks"] = r.frame_blocks;
  j["map_blocks"] = r.map_blocks;
  nlohmann::json motion{{"status", toString(u.status)},
                        {"quality", sixDecimals(motionQuality(u, map_settings))}};
  if (u.motion_known) {
    motion["dx"] = sixDecimals(u.motion.x);
    motion["dy"] = sixDecimals(u.motion.y);
    motion["dyaw_deg"] = sixDecimals(rad2deg(u.motion.yaw));
  } else {
    motion["dx"] = motion["dy"] = motion["dyaw_deg"] = nullptr;
  }
  if (u.match.valid) {
    motion["score_m"] = sixDecimals(u.match.score);
    motion["margin_m"] = std::isfinite(u.match.margin) ? nlohmann::json(sixDecimals(u.match.margin))
                                                       : nlohmann::json(nullptr);
    motion["overlap"] = u.match.overlap;
  }
  j["motion"] = motion;
  j["pose"] = {{"x", sixDecimals(u.pose.x)},
               {"y", sixDecimals(u.pose.y)},
               {"yaw_deg", sixDecimals(rad2deg(u.pose.yaw))}};
  j["attitude"] = {{"roll_deg", sixDecimals(rad2deg(r.attitude.roll))},
                   {"pitch_deg", sixDecimals(rad2deg(r.attitude.pitch))}};
  if (r.odometry)
    j["odometry"] = {{"dx", sixDecimals(r.odometry->x)},
                     {"dy", sixDecimals(r.odometry->y)},
                     {"dyaw_deg", sixDecimals(rad2deg(r.odometry->yaw))}};
  j["features"] = presentFeatureNames(r);
  nlohmann::json where = nlohmann::json::object();
  for (std::size_t k = 0; k < r.features.size(); ++k) {
    if (!r.features[k].present) continue;
    nlohmann::json list = nlohmann::json::array();
    for (const Eigen::Vector2d& c : r.trigger_centres[k])
      list.push_back({sixDecimals(c.x()), sixDecimals(c.y())});
    where[r.features[k].name] = list;
  }
  j["feature_blocks"] = where;
  j["action"] = r.inference.conclusion;
  j["rule_path"] = r.inference.fired;
  j["time_ms"] = std::round(r.time_ms * 1000) / 1000;
  if (training) {
    nlohmann::json t{{"expected", training->expected}, {"corrected", training->corrected}};
    if (training->rule_added >= 0) {
      t["rule_added"] = training->rule_added;
      t["rule"] = training->rule_text;
      t["attached_to"] = training->attached_to;
      t["branch"] = training->branch;
      t["checked_against"] = training->checked_against;
      if (!training->cornerstone_from.empty()) t["cornerstone_from"] = training->cornerstone_from;
    }
    if (!training->error.empty()) t["error"] = training->error;
    j["training"] = t;
  }
  return j;
}

}  // namespace pcl_terrain
