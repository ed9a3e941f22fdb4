#include "pcl_terrain/ground/ground_record.h"

#include <pcl_terrain/common/angles.h>
#include <pcl_terrain/common/json_lines.h>

#include <cmath>

namespace pcl_terrain {

namespace {
using io::sixDecimals;
}  // namespace

nlohmann::json toGroundRecord(const std::string& file, const GroundSegmentationResult& r) {
  nlohmann::json j = io::fileRecord(kGroundSchema, file, toString(r.status));
  if (r.status == Status::Error) {
    j["error"] = r.error;
    return j;
  }
  j["points"] = r.points;
  j["ground_points"] = r.ground_points;
  j["voted_points"] = r.voted_points;
  j["cells"] = r.cells;
  j["passable_cells"] = r.passable_cells;
  j["time_ms"] = sixDecimals(r.time_ms);
  j["wall_ms"] = sixDecimals(r.wall_ms);
  j["sensor_height_m"] = sixDecimals(r.sensor_height);
  j["attitude"] = {{"pitch_deg", sixDecimals(rad2deg(r.attitude_pitch))},
                   {"roll_deg", sixDecimals(rad2deg(r.attitude_roll))}};
  j["seed_found"] = r.seed_found;
  if (!r.origin_offset.isZero())
    j["origin_offset"] = {r.origin_offset.x(), r.origin_offset.y(), r.origin_offset.z()};
  if (r.status == Status::InsufficientData) j["error"] = r.error;
  return j;
}

}  // namespace pcl_terrain
