#pragma once
// How pcl_terrain_classify prints one outcome: a readable line or its classify/1 record.
#include "classify_job.h"

#include <nlohmann/json.hpp>

#include <string>

namespace pcl_terrain::apps {

/// The classify/1 record (pcl_terrain/hough/classification_record.h) plus "outputs" (the files
/// written, as every tool names them) when files were written.
nlohmann::json toJson(const FileOutcome& outcome, const SensorMount& mount);

/// "file: floor, passable, plane rho_x 0.0 deg rho_y 0.0 deg d -0.50 m, hits ... [done, 0.4 ms : N
/// points]"
std::string toLine(const FileOutcome& outcome);

}  // namespace pcl_terrain::apps
