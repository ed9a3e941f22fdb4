#pragma once
// How pcl_terrain_map prints a frame: one readable line, or one "map/1" JSON record (JSON Lines).
#include <pcl_terrain/driving/driving_session.h>

#include <nlohmann/json.hpp>

#include <optional>
#include <string>

namespace pcl_terrain::apps {

/// The record of one frame, into `record` (which holds the schema): file, status, points, grid,
/// blocks, map_blocks, motion {dx, dy, dyaw_deg, quality, status, score_m, margin_m, overlap}, pose
/// {x, y, yaw_deg}, attitude, odometry, features (names present), feature_blocks {name: [[x, y],
/// ...]} (robot frame [m]), action, rule_path, time_ms, training.
void fillJson(nlohmann::json& record, const std::string& file, const DrivingFrame& r,
              const BlockTerrainMapSettings& map_settings,
              const std::optional<RuleCorrection>& training);
/// One readable line (with a second line for training).
std::string toLine(const std::string& file, const DrivingFrame& r,
                   const BlockTerrainMapSettings& map_settings,
                   const std::optional<RuleCorrection>& training);

}  // namespace pcl_terrain::apps
