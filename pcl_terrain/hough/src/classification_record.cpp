#include "pcl_terrain/hough/classification_record.h"

#include <pcl_terrain/common/angles.h>
#include <pcl_terrain/common/json_lines.h>
#include <pcl_terrain/common/json_number.h>

#include <cmath>
#include <stdexcept>

namespace pcl_terrain {

namespace {
using io::sixDecimals;
}  // namespace

pcl::ModelCoefficients robotFrameCoefficients(const HoughPlane& plane, const SensorMount& mount) {
  // n . (p - s) = d in the Hough frame (origin at the sensor s) is n . p - (d + n . s) = 0.
  const Eigen::Vector3d n = plane.normal();
  const double d = plane.d + n.dot(mount.sensorPosition());
  pcl::ModelCoefficients c;
  c.values = {static_cast<float>(n.x()), static_cast<float>(n.y()), static_cast<float>(n.z()),
              static_cast<float>(-d)};
  return c;
}

nlohmann::json toClassifyRecord(const std::string& file, const TerrainClassification& r,
                                const SensorMount& mount, long drivable_points) {
  nlohmann::json j = io::fileRecord(kClassifySchema, file, toString(r.status));
  if (r.status == Status::Error) {
    j["error"] = r.error;
    return j;
  }
  j["points"] = r.points;
  j["time_ms"] = sixDecimals(r.time_ms);
  if (r.status == Status::InsufficientData) {
    j["class"] = nullptr;
    j["passable"] = false;
    j["error"] = r.error;
    return j;
  }
  j["class"] = toString(r.terrain_class);
  j["passable"] = r.passable;
  const pcl::ModelCoefficients c = robotFrameCoefficients(r.plane, mount);
  j["plane"] = {{"rho_x_deg", sixDecimals(rad2deg(r.plane.rho_x))},
                {"rho_y_deg", sixDecimals(rad2deg(r.plane.rho_y))},
                {"d_m", sixDecimals(r.plane.d)},
                {"coefficients",
                 {sixDecimals(c.values[0]), sixDecimals(c.values[1]), sixDecimals(c.values[2]),
                  sixDecimals(c.values[3])}}};
  j["bin"] = {{"rho_x_deg", sixDecimals(rad2deg(r.bin_plane.rho_x))},
              {"rho_y_deg", sixDecimals(rad2deg(r.bin_plane.rho_y))},
              {"d_m", sixDecimals(r.bin_plane.d)}};
  j["step_m"] = sixDecimals(r.step_height);
  j["inclination_deg"] = sixDecimals(rad2deg(r.inclination));
  j["floor_hits"] = r.floor_hits;
  j["max_hits"] = r.max_hits;
  j["peak_bins"] = r.peak_bins;
  j["off_plane_share"] = sixDecimals(r.off_plane_share);
  j["obstacle_by_check"] = r.obstacle_by_check;
  j["off_plane_is_terrain"] = r.off_plane_is_terrain;
  if (drivable_points >= 0) j["drivable_points"] = drivable_points;
  return j;
}

ClassificationRecord fromClassifyRecord(const nlohmann::json& j) {
  auto need = [&](const char* key) -> const nlohmann::json& {
    if (!j.is_object() || !j.contains(key))
      throw std::invalid_argument(std::string("missing key '") + key + "'");
    return j.at(key);
  };
  auto text = [&](const char* key) {
    const nlohmann::json& v = need(key);
    if (!v.is_string()) throw std::invalid_argument(std::string("'") + key + "' must be a string");
    return v.get<std::string>();
  };
  if (j.is_object() && j.contains("schema") &&
      !(j["schema"].is_string() && j["schema"] == kClassifySchema))
    throw std::invalid_argument("schema " + j["schema"].dump() + " is not " + kClassifySchema);
  ClassificationRecord r;
  r.file = text("file");
  const std::string status = text("status");
  const std::optional<Status> s = fromString<Status>(status);
  if (!s) throw std::invalid_argument("unknown status '" + status + "'");
  r.status = *s;
  if (j.contains("error") && j["error"].is_string()) r.error = j["error"].get<std::string>();
  // Range-checked before conversion: -1 points or 2.5 points is a damaged record, not 0 or 2.
  if (j.contains("points")) r.points = io::jsonNumber<std::size_t>(j["points"], "points");
  if (j.contains("time_ms")) {
    r.time_ms = io::jsonNumber<double>(j["time_ms"], "time_ms");
    if (r.time_ms < 0.0) throw std::invalid_argument("'time_ms' must be >= 0");
  }
  if (r.status == Status::Ok) {
    const std::string cls = text("class");
    r.terrain_class = fromString<TerrainClass>(cls);
    if (!r.terrain_class) throw std::invalid_argument("unknown class '" + cls + "'");
    if (!need("passable").is_boolean())
      throw std::invalid_argument("'passable' must be true or false");
    r.passable = j["passable"].get<bool>();
  }
  return r;
}

}  // namespace pcl_terrain
