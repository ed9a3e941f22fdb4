#include "manifest.h"

#include <pcl_terrain/common/angles.h>

#include <pcl_terrain/common/json_input.h>
#include <pcl_terrain/common/json_number.h>
#include <pcl_terrain/common/sensor_mount.h>
#include <pcl_terrain/common/text_file.h>
#include <pcl_terrain/hough/classification_record.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <stdexcept>
#include <sstream>

namespace pcl_terrain::apps {
namespace fs = std::filesystem;

namespace {

// The manifest's fields, each checked before conversion: a wrong type or an absurd number names the
// key and the value as written (nlohmann's own text names neither).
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

double numberField(const nlohmann::json& j, const char* key, double fallback) {
  return j.contains(key) ? io::jsonNumber<double>(j[key], key) : fallback;
}

}  // namespace

SensorMount truthMount(const Truth& truth) {
  SensorMount mount;
  mount.height = truth.sensor_height;
  mount.forward = truth.sensor_forward;
  mount.pitch = deg2rad(truth.pitch_deg);
  mount.roll = deg2rad(truth.roll_deg);
  mount.yaw = deg2rad(truth.yaw_deg);
  return mount;
}

std::vector<Record> readManifest(const std::string& path, std::vector<InputError>& errors) {
  std::vector<Record> out;
  std::string text, error;
  if (!io::readTextFile(path, text, error)) {
    errors.push_back({path, "cannot read manifest: " + error});
    return out;
  }
  std::istringstream in(text);
  const fs::path dir = fs::path(path).parent_path();
  const std::string none;
  const bool yes = true;
  std::string line;
  for (std::size_t n = 1; std::getline(in, line); ++n) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::string where = path + ":" + std::to_string(n);
    try {
      const auto j = io::parseJson(line);
      if (!j.is_object()) throw std::invalid_argument("expected a JSON object");
      Record r;
      Truth& t = r.truth;
      t.file = textField(j, "file", nullptr);
      t.path = fs::path(t.file).is_absolute() ? t.file : (dir / t.file).string();
      t.dataset = textField(j, "dataset", &none);
      t.scene = textField(j, "scene", &none);
      t.tag = textField(j, "tag", &t.scene);
      t.sensor = textField(j, "sensor", &none);
      t.valid = booleanField(j, "valid", &yes);
      const std::string cls = textField(j, "class", nullptr);
      const auto c = fromString<TerrainClass>(cls);
      if (t.valid && !c) throw std::runtime_error("unknown class '" + cls + "'");
      if (c) t.terrain_class = *c;
      t.passable = booleanField(j, "passable", nullptr);
      const SensorMount defaults;
      t.sensor_height = numberField(j, "sensor_height_m", defaults.height);
      t.sensor_forward = numberField(j, "sensor_forward_m", defaults.forward);
      t.pitch_deg = numberField(j, "pitch_deg", 0.0);
      t.roll_deg = numberField(j, "roll_deg", 0.0);
      t.yaw_deg = numberField(j, "yaw_deg", 0.0);
      truthMount(t).validate();  // a mount the classifier would refuse: "sensor mount: <why>"
      const std::string robot = "robot";
      const std::string frame = textField(j, "frame", &robot);
      if (frame != "robot" && frame != "sensor")
        throw std::invalid_argument("'frame' is '" + frame + "', must be \"robot\" or \"sensor\"");
      t.robot_frame = frame == "robot";
      out.push_back(std::move(r));
    } catch (const std::exception& e) {
      errors.push_back({where, e.what()});
    }
  }
  return out;
}

void readClassifierResults(const std::string& path, std::vector<Record>& records,
                           std::vector<InputError>& errors) {
  std::string text, error;
  if (!io::readTextFile(path, text, error)) {
    errors.push_back({path, "cannot read classifier results: " + error});
    return;
  }
  std::istringstream in(text);
  std::map<std::string, std::size_t> by_path;
  for (std::size_t i = 0; i < records.size(); ++i)
    by_path[fs::weakly_canonical(records[i].truth.path).string()] = i;
  std::string line;
  for (std::size_t n = 1; std::getline(in, line); ++n) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::string where = path + ":" + std::to_string(n);
    try {
      const ClassificationRecord given = fromClassifyRecord(io::parseJson(line));
      const std::string& file = given.file;
      std::size_t index = records.size();
      const auto it = by_path.find(fs::weakly_canonical(file).string());
      if (it != by_path.end())
        index = it->second;
      else
        for (std::size_t i = 0; i < records.size();
             ++i) {  // written from another directory: match the tail
          const std::string& rel = records[i].truth.file;
          if (file.size() >= rel.size() &&
              file.compare(file.size() - rel.size(), rel.size(), rel) == 0) {
            index = i;
            break;
          }
        }
      if (index == records.size())
        throw std::runtime_error("'" + file + "' is not in the manifest");
      Prediction p;
      p.status = toString(given.status);
      if (given.terrain_class) p.terrain_class = *given.terrain_class;
      p.passable = given.passable;
      p.time_ms = given.time_ms;
      p.points = given.points;
      p.error = given.error;
      records[index].predictions["given"] = p;
    } catch (const std::exception& e) {
      errors.push_back({where, e.what()});
    }
  }
  for (const auto& r : records)
    if (!r.predictions.count("given")) errors.push_back({r.truth.file, "no classifier result"});
}

}  // namespace pcl_terrain::apps
