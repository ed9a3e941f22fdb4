#pragma once
/// \file map_record.h
/// \brief The JSON record of one frame of a drive ("map/1"), written by pcl_terrain_map --json and
/// returned by Python's DrivingSession.process. Defined once, here, beside the frame it describes.
///
/// Keys: schema, file, status (ok | error), error (when not ok), points, grid ("ok" or why no grid
/// was found), blocks (the frame's strongest grid), map_blocks [count], motion {status, quality,
/// dx, dy [m], dyaw_deg (null while unknown), score_m, margin_m, overlap (when matched)}, pose {x,
/// y [m], yaw_deg}, attitude {roll_deg, pitch_deg}, odometry {dx, dy, dyaw_deg} (when given),
/// features (names present), feature_blocks {name: [[x, y], ...]} (robot frame [m]), action,
/// rule_path (rule ids), time_ms [ms], training {expected, corrected, rule_added, rule,
/// attached_to, branch, checked_against, cornerstone_from, error} (when a correction was given).
/// Figures are rounded to six decimals, so that a record reads the same on every run.

#include <pcl_terrain/driving/driving_session.h>

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

namespace pcl_terrain {

/// \brief Name and version of the record.
constexpr const char* kMapSchema = "map/1";

/// \brief The names of the features present in a frame, in detector order.
std::vector<std::string> presentFeatureNames(const DrivingFrame& frame);

/// \brief The map/1 record of one frame; map_settings gives the motion quality's scale.
nlohmann::json toMapRecord(const std::string& file, const DrivingFrame& frame,
                           const BlockTerrainMapSettings& map_settings,
                           const std::optional<RuleCorrection>& training = std::nullopt);

}  // namespace pcl_terrain
