#pragma once
// How pcl_terrain_map prints a frame: one readable line, or one JSON object (JSON Lines).
#include "map_session.h"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>

namespace pcl_terrain::apps {

/// What --train did for a frame the operator commented on.
struct TrainingOutcome {
  std::string expected;          // the operator's action
  bool corrected = false;        // the rules concluded something else
  int rule_added = -1;           // id of the new rule, -1 if none
  std::string rule_text;         // "IF ... THEN ..."
  int attached_to = -1;          // rule whose null branch now holds the new rule
  std::string branch;            // "except" or "if_not"
  int checked_against = -1;      // rule whose cornerstone the new rule was checked against
  std::string cornerstone_from;  // frame that gave that cornerstone, if this run added it
  std::string error;             // why the rule was rejected (the rules are unchanged)
};

/// One JSON object: file, status, points, blocks, map_blocks, motion {dx, dy, dyaw_deg, quality,
/// status, score_m, margin_m, overlap}, pose {x, y, yaw_deg}, attitude, features (names present),
/// feature_blocks {name: [[x, y], ...]} (robot frame [m]), action, rule_path, time_ms, training.
nlohmann::json toJson(const FrameReport& r, const BlockTerrainMapSettings& map_settings,
                      const std::optional<TrainingOutcome>& training);
/// One readable line (with a second line for training).
std::string toLine(const FrameReport& r, const BlockTerrainMapSettings& map_settings,
                   const std::optional<TrainingOutcome>& training);

}  // namespace pcl_terrain::apps
