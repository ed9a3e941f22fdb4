#pragma once
/// \file ground_record.h
/// \brief The JSON record of one ground segmentation ("ground/1"), written by pcl_terrain_ground
/// --json. Defined once, here, beside the result it describes.
///
/// Keys: schema, file, status (ok | insufficient_data | error), error (when not ok), points,
/// ground_points, voted_points, cells (cells holding points), passable_cells, time_ms [ms: the
/// segmentation's CPU time on its thread, as the benchmarks count], wall_ms [ms: elapsed],
/// sensor_height_m, attitude {pitch_deg, roll_deg} (what the scan was levelled by), seed_found,
/// origin_offset [x, y, z] (only for re-centred input) [m].

#include <pcl_terrain/ground/ground_segmenter.h>

#include <nlohmann/json.hpp>

#include <string>

namespace pcl_terrain {

/// \brief Name and version of the record.
constexpr const char* kGroundSchema = "ground/1";

/// \brief The ground/1 record of one result.
nlohmann::json toGroundRecord(const std::string& file, const GroundSegmentationResult& result);

}  // namespace pcl_terrain
