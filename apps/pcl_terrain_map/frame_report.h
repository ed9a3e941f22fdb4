#pragma once
// How pcl_terrain_map prints a frame as a readable line; its JSON record is the driving module's
// map/1 (pcl_terrain/driving/map_record.h).
#include <pcl_terrain/driving/map_record.h>

#include <optional>
#include <string>

namespace pcl_terrain::apps {

/// One readable line (with a second line for training).
std::string toLine(const std::string& file, const DrivingFrame& r,
                   const BlockTerrainMapSettings& map_settings,
                   const std::optional<RuleCorrection>& training);

}  // namespace pcl_terrain::apps
