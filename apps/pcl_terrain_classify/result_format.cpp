#include "result_format.h"

#include <cstdio>

namespace pcl_terrain::apps {

namespace {
double round6(double v) { return std::round(v * 1e6) / 1e6; }
}  // namespace

nlohmann::json toJson(const FileOutcome& o) {
  const TerrainClassification& r = o.result;
  nlohmann::json j;
  j["file"] = o.file;
  j["status"] = toString(r.status);
  if (r.status == ClassificationStatus::Error) {
    j["error"] = r.error;
    return j;
  }
  j["points"] = r.points;
  if (r.status == ClassificationStatus::InsufficientData) {
    j["class"] = nullptr;
    j["passable"] = false;
    j["error"] = r.error;
    j["time_ms"] = round6(r.time_ms);
    return j;
  }
  j["class"] = toString(r.terrain_class);
  j["passable"] = r.passable;
  const pcl::ModelCoefficients c = r.plane.coefficients();
  j["plane"] = {{"rho_x_deg", round6(rad2deg(r.plane.rho_x))},
                {"rho_y_deg", round6(rad2deg(r.plane.rho_y))},
                {"d_m", round6(r.plane.d)},
                {"coefficients", {round6(c.values[0]), round6(c.values[1]), round6(c.values[2]), round6(c.values[3])}}};
  j["bin"] = {{"rho_x_deg", round6(rad2deg(r.bin_plane.rho_x))},
              {"rho_y_deg", round6(rad2deg(r.bin_plane.rho_y))},
              {"d_m", round6(r.bin_plane.d)}};
  j["step_m"] = round6(r.step_height);
  j["inclination_deg"] = round6(rad2deg(r.inclination));
  j["floor_hits"] = r.floor_hits;
  j["max_hits"] = r.max_hits;
  j["peak_bins"] = r.peak_bins;
  j["off_plane_share"] = round6(r.off_plane_share);
  j["obstacle_by_check"] = r.obstacle_by_check;
  j["off_plane_is_terrain"] = r.off_plane_is_terrain;
  j["time_ms"] = round6(r.time_ms);
  if (!o.labels_file.empty()) {
    j["labels_file"] = o.labels_file;
    j["drivable_points"] = o.labelled_drivable;
  }
  return j;
}

std::string toLine(const FileOutcome& o) {
  const TerrainClassification& r = o.result;
  char buf[512];
  if (r.status == ClassificationStatus::Error) return o.file + ": error: " + r.error;
  if (r.status == ClassificationStatus::InsufficientData) return o.file + ": " + r.error;
  std::snprintf(buf, sizeof(buf),
                "%s, %s, plane rho_x %.1f deg rho_y %.1f deg d %.3f m, hits floor %zu max %zu of %zu, "
                "%zu peak bins [done, %.2f ms : %zu points]",
                toString(r.terrain_class), r.passable ? "passable" : "not passable",
                rad2deg(r.plane.rho_x), rad2deg(r.plane.rho_y), r.plane.d, r.floor_hits, r.max_hits,
                r.points, r.peak_bins, r.time_ms, r.points);
  std::string line = o.file + ": " + buf;
  if (r.obstacle_by_check) {
    std::snprintf(buf, sizeof(buf), " (obstacle check: %.0f%% of the look-ahead stands off the planes)",
                  100.0 * r.off_plane_share);
    line += buf;
  }
  return line;
}

}  // namespace pcl_terrain::apps
