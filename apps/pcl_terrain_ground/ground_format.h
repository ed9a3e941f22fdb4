#pragma once
// How pcl_terrain_ground prints one outcome: a readable line or its ground/1 record.
#include "ground_job.h"

#include <nlohmann/json.hpp>

#include <string>

namespace pcl_terrain::apps {

/// The ground/1 record (pcl_terrain/ground/ground_record.h) plus "outputs" when files were written.
nlohmann::json toJson(const GroundOutcome& outcome);

/// "file: 46123 of 115200 points ground, 512 cells (430 passable), sensor 1.73 m [done, 3.2 ms :
/// 115200 points]"
std::string toLine(const GroundOutcome& outcome);

}  // namespace pcl_terrain::apps
