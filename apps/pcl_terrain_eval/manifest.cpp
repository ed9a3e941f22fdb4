#include "manifest.h"

#include <pcl_terrain/common/json_input.h>
#include <pcl_terrain/common/sensor_mount.h>
#include <pcl_terrain/common/text_file.h>
#include <pcl_terrain/hough/classification_record.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <sstream>

namespace pcl_terrain::apps {
namespace fs = std::filesystem;

std::vector<Record> readManifest(const std::string& path, std::vector<InputError>& errors) {
  std::vector<Record> out;
  std::string text, error;
  if (!io::readTextFile(path, text, error)) {
    errors.push_back({path, "cannot read manifest: " + error});
    return out;
  }
  std::istringstream in(text);
  const fs::path dir = fs::path(path).parent_path();
  std::string line;
  for (std::size_t n = 1; std::getline(in, line); ++n) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::string where = path + ":" + std::to_string(n);
    try {
      const auto j = io::parseJson(line);
      Record r;
      Truth& t = r.truth;
      t.file = j.at("file").get<std::string>();
      t.path = fs::path(t.file).is_absolute() ? t.file : (dir / t.file).string();
      t.dataset = j.value("dataset", "");
      t.scene = j.value("scene", "");
      t.tag = j.value("tag", t.scene);
      t.sensor = j.value("sensor", "");
      t.valid = j.value("valid", true);
      const std::string cls = j.at("class").get<std::string>();
      const auto c = fromString<TerrainClass>(cls);
      if (t.valid && !c) throw std::runtime_error("unknown class '" + cls + "'");
      if (c) t.terrain_class = *c;
      t.passable = j.at("passable").get<bool>();
      const SensorMount defaults;
      t.sensor_height = j.value("sensor_height_m", defaults.height);
      t.sensor_forward = j.value("sensor_forward_m", defaults.forward);
      t.pitch_deg = j.value("pitch_deg", 0.0);
      t.roll_deg = j.value("roll_deg", 0.0);
      t.yaw_deg = j.value("yaw_deg", 0.0);
      t.robot_frame = j.value("frame", "robot") == "robot";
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
