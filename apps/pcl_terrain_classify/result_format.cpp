#include "result_format.h"

#include <pcl_terrain/hough/classification_record.h>

#include <cstdio>

namespace pcl_terrain::apps {

nlohmann::json toJson(const FileOutcome& o, const SensorMount& mount) {
  const long drivable = o.result.status == Status::Ok ? static_cast<long>(o.drivable_points) : -1;
  nlohmann::json j = toClassifyRecord(o.file, o.result, mount, drivable);
  if (!o.outputs.empty()) j["outputs"] = o.outputs;
  return j;
}

std::string toLine(const FileOutcome& o) {
  const TerrainClassification& r = o.result;
  char buf[512];
  if (r.status == Status::Error) return o.file + ": " + r.error;
  if (r.status == Status::InsufficientData) return o.file + ": " + r.error;
  std::snprintf(
      buf, sizeof(buf),
      "%s, %s, plane rho_x %.1f deg rho_y %.1f deg d %.3f m, hits floor %zu max %zu of %zu, "
      "%zu peak bins [done, %.2f ms : %zu points]",
      toString(r.terrain_class), r.passable ? "passable" : "not passable", rad2deg(r.plane.rho_x),
      rad2deg(r.plane.rho_y), r.plane.d, r.floor_hits, r.max_hits, r.points, r.peak_bins, r.time_ms,
      r.points);
  std::string line = o.file + ": " + buf;
  if (r.obstacle_by_check) {
    std::snprintf(buf, sizeof(buf),
                  " (obstacle check: %.0f%% of the look-ahead stands off the planes)",
                  100.0 * r.off_plane_share);
    line += buf;
  }
  return line;
}

}  // namespace pcl_terrain::apps
