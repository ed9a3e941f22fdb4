#include "pcl_terrain/sim/manifest_record.h"

#include <pcl_terrain/common/angles.h>
#include <pcl_terrain/common/json_number.h>

#include <stdexcept>

namespace pcl_terrain::sim {

namespace {

// Each field checked before conversion: a wrong type or an absurd number names the key and the
// value as written (nlohmann's own text names neither).
std::string textField(const nlohmann::json& j, const char* key, const std::string* fallback) {
  if (!j.contains(key)) {
    if (fallback) return *fallback;
    throw std::invalid_argument(std::string("'") + key + "' is missing");
  }
  if (!j[key].is_string())
    throw std::invalid_argument(std::string("'") + key + "' must be a string");
  return j[key].get<std::string>();
}

bool booleanField(const nlohmann::json& j, const char* key, const bool* fallback) {
  if (!j.contains(key)) {
    if (fallback) return *fallback;
    throw std::invalid_argument(std::string("'") + key + "' is missing");
  }
  if (!j[key].is_boolean())
    throw std::invalid_argument(std::string("'") + key + "' must be true or false");
  return j[key].get<bool>();
}

template <typename T>
T numberField(const nlohmann::json& j, const char* key, T fallback) {
  return j.contains(key) ? io::jsonNumber<T>(j[key], key) : fallback;
}

}  // namespace

nlohmann::json toManifestLine(const ManifestEntry& e) {
  return {{"file", e.file},
          {"dataset", e.dataset},
          {"scene", e.scene},
          {"tag", e.tag},
          {"class", e.valid ? toString(e.terrain_class) : "none"},
          {"passable", e.valid && e.passable},
          {"valid", e.valid},
          {"sensor", e.sensor},
          {"frame", e.robot_frame ? "robot" : "sensor"},
          {"sensor_height_m", e.mount.height},
          {"sensor_forward_m", e.mount.forward},
          {"pitch_deg", rad2deg(e.mount.pitch)},
          {"roll_deg", rad2deg(e.mount.roll)},
          {"yaw_deg", rad2deg(e.mount.yaw)},
          {"points", e.points},
          {"seed", e.seed},
          {"sunlight", e.sunlight}};
}

ManifestEntry manifestEntryFromJson(const nlohmann::json& j) {
  if (!j.is_object()) throw std::invalid_argument("expected a JSON object");
  const std::string none;
  const bool yes = true;
  ManifestEntry e;
  e.file = textField(j, "file", nullptr);
  e.dataset = textField(j, "dataset", &none);
  e.scene = textField(j, "scene", &none);
  e.tag = textField(j, "tag", &e.scene);
  e.sensor = textField(j, "sensor", &none);
  e.valid = booleanField(j, "valid", &yes);
  const std::string name = textField(j, "class", nullptr);
  const auto c = fromString<TerrainClass>(name);
  if (e.valid && !c) throw std::runtime_error("unknown class '" + name + "'");
  if (c) e.terrain_class = *c;
  e.passable = booleanField(j, "passable", nullptr);
  const SensorMount defaults;
  e.mount.height = numberField(j, "sensor_height_m", defaults.height);
  e.mount.forward = numberField(j, "sensor_forward_m", defaults.forward);
  e.mount.pitch = deg2rad(numberField(j, "pitch_deg", 0.0));
  e.mount.roll = deg2rad(numberField(j, "roll_deg", 0.0));
  e.mount.yaw = deg2rad(numberField(j, "yaw_deg", 0.0));
  e.mount.validate();  // a mount the classifier would refuse: "sensor mount: <why>"
  const std::string robot = "robot";
  const std::string frame = textField(j, "frame", &robot);
  if (frame != "robot" && frame != "sensor")
    throw std::invalid_argument("'frame' is '" + frame + "', must be \"robot\" or \"sensor\"");
  e.robot_frame = frame == "robot";
  e.points = numberField<std::size_t>(j, "points", 0);
  e.seed = numberField<std::uint64_t>(j, "seed", 0);
  e.sunlight = numberField(j, "sunlight", 0.0);
  return e;
}

}  // namespace pcl_terrain::sim
