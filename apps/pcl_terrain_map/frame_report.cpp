#include "frame_report.h"

#include <pcl_terrain/common/angles.h>

#include <cmath>
#include <cstdio>
#include <sstream>

namespace pcl_terrain::apps {

namespace {
std::string rulePath(const std::vector<int>& fired) {
  std::string s;
  for (int id : fired) s += (s.empty() ? "" : " > ") + std::to_string(id);
  return s;
}
}  // namespace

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
  const std::vector<std::string> names = presentFeatureNames(r);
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
