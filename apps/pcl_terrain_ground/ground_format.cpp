#include "ground_format.h"

#include <pcl_terrain/common/angles.h>
#include <pcl_terrain/ground/ground_record.h>

#include <cstdio>

namespace pcl_terrain::apps {

nlohmann::json toJson(const GroundOutcome& o) {
  nlohmann::json j = toGroundRecord(o.file, o.result);
  if (!o.written.empty()) j["outputs"] = o.written;
  return j;
}

std::string toLine(const GroundOutcome& o) {
  const GroundSegmentationResult& r = o.result;
  if (r.status != Status::Ok) return o.file + ": " + r.error;
  char buf[400];
  std::snprintf(buf, sizeof(buf),
                "%zu of %zu points ground, %zu cells (%zu passable), sensor %.2f m, levelled by "
                "pitch %.1f roll %.1f "
                "deg [done, %.2f ms : %zu points]",
                r.ground_points, r.points, r.cells, r.passable_cells, r.sensor_height,
                rad2deg(r.attitude_pitch), rad2deg(r.attitude_roll), r.time_ms, r.points);
  std::string line = o.file + ": " + buf;
  if (!r.origin_offset.isZero()) {
    std::snprintf(buf, sizeof(buf), " (re-centred by %.0f, %.0f, %.0f m)", r.origin_offset.x(),
                  r.origin_offset.y(), r.origin_offset.z());
    line += buf;
  }
  return line;
}

}  // namespace pcl_terrain::apps
