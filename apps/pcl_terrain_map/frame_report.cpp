#include "frame_report.h"

#include <pcl_terrain/common/angles.h>

#include <cmath>
#include <cstdio>
#include <sstream>

namespace pcl_terrain::apps {

namespace {
// Rounded for printing: JSON output is compared across runs and machines by users.
double round6(double v) {
  return std::round(v * 1e6) / 1e6;
}

std::vector<std::string> presentFeatures(const DrivingFrame& r) {
  std::vector<std::string> names;
  for (const BlockFeature& f : r.features)
    if (f.present) names.push_back(f.name);
  return names;
}

std::string rulePath(const std::vector<int>& fired) {
  std::string s;
  for (int id : fired) s += (s.empty() ? "" : " > ") + std::to_string(id);
  return s;
}
}  // namespace

void fillJson(nlohmann::json& j, const std::string& file, const DrivingFrame& r,
              const BlockTerrainMapSettings& map_settings,
              const std::optional<RuleCorrection>& training) {
  j["file"] = file;
  j["status"] = toString(r.status);
  if (r.status != Status::Ok) {
    j["error"] = r.error;
    return;
  }
  const MapUpdate& u = r.update;
  j["points"] = r.points;
  j["grid"] = r.extraction;
  j["blocks"] = r.frame_blocks;
  j["map_blocks"] = r.map_blocks;
  nlohmann::json motion{{"status", toString(u.status)},
                        {"quality", round6(motionQuality(u, map_settings))}};
  if (u.motion_known) {
    motion["dx"] = round6(u.motion.x);
    motion["dy"] = round6(u.motion.y);
    motion["dyaw_deg"] = round6(rad2deg(u.motion.yaw));
  } else {
    motion["dx"] = motion["dy"] = motion["dyaw_deg"] = nullptr;
  }
  if (u.match.valid) {
    motion["score_m"] = round6(u.match.score);
    motion["margin_m"] = std::isfinite(u.match.margin) ? nlohmann::json(round6(u.match.margin))
                                                       : nlohmann::json(nullptr);
    motion["overlap"] = u.match.overlap;
  }
  j["motion"] = motion;
  j["pose"] = {
      {"x", round6(u.pose.x)}, {"y", round6(u.pose.y)}, {"yaw_deg", round6(rad2deg(u.pose.yaw))}};
  j["attitude"] = {{"roll_deg", round6(rad2deg(r.attitude.roll))},
                   {"pitch_deg", round6(rad2deg(r.attitude.pitch))}};
  if (r.odometry)
    j["odometry"] = {{"dx", round6(r.odometry->x)},
                     {"dy", round6(r.odometry->y)},
                     {"dyaw_deg", round6(rad2deg(r.odometry->yaw))}};
  j["features"] = presentFeatures(r);
  nlohmann::json where = nlohmann::json::object();
  for (std::size_t k = 0; k < r.features.size(); ++k) {
    if (!r.features[k].present) continue;
    nlohmann::json list = nlohmann::json::array();
    for (const Eigen::Vector2d& c : r.trigger_centres[k])
      list.push_back({round6(c.x()), round6(c.y())});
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
}

std::string toLine(const std::string& file, const DrivingFrame& r,
                   const BlockTerrainMapSettings& map_settings,
                   const std::optional<RuleCorrection>& training) {
  std::ostringstream s;
  s << file << ": ";
  const MapUpdate& u = r.update;
  char buf[256];
  std::snprintf(buf, sizeof buf, "%zu blocks, map %zu; ", r.frame_blocks, r.map_blocks);
  s << buf;
  if (u.motion_known) {
    std::snprintf(buf, sizeof buf, "motion dx %+.3f dy %+.3f m dyaw %+.1f deg (%s, quality %.2f",
                  u.motion.x, u.motion.y, rad2deg(u.motion.yaw), toString(u.status),
                  motionQuality(u, map_settings));
    s << buf;
    if (u.match.valid) {
      std::snprintf(buf, sizeof buf, ", score %.3f m, %zu overlap", u.match.score, u.match.overlap);
      s << buf;
    }
    s << ")";
  } else {
    s << "motion unknown (" << toString(u.status);
    if (r.extraction != "ok") s << ": " << r.extraction;
    s << ")";
  }
  const std::vector<std::string> names = presentFeatures(r);
  s << "; features:";
  if (names.empty()) s << " none";
  for (const std::string& n : names) s << " " << n;
  s << "; action: " << r.inference.conclusion << " [rules " << rulePath(r.inference.fired) << "]";
  std::snprintf(buf, sizeof buf, " [done, %.1f ms : %zu points]", r.time_ms, r.points);
  s << buf;
  if (training) {
    s << "\n  operator: " << training->expected;
    if (!training->corrected)
      s << " (agrees)";
    else if (training->rule_added >= 0) {
      s << " -> rule " << training->rule_added << " added: " << training->rule_text << ", on the "
        << training->branch << " branch of rule " << training->attached_to
        << ", checked against the cornerstone of rule " << training->checked_against;
      if (!training->cornerstone_from.empty()) s << " (" << training->cornerstone_from << ")";
    } else {
      s << " -> rejected: " << training->error;
    }
  }
  return s.str();
}

}  // namespace pcl_terrain::apps
