#pragma once
// How pcl_terrain_classify prints one outcome: a readable line or a JSON object.
#include "classify_job.h"

#include <nlohmann/json.hpp>

#include <string>

namespace pcl_terrain::apps {

/// JSON object with file, status, class, passable, plane, floor_hits, max_hits, peak_bins, points,
/// time_ms (and error when failed). Keys are documented in the README.
nlohmann::json toJson(const FileOutcome& outcome);

/// "file: floor, passable, plane rho_x 0.0 deg rho_y 0.0 deg d -0.50 m, hits 22986/22986, 0.4 ms"
std::string toLine(const FileOutcome& outcome);

}  // namespace pcl_terrain::apps
