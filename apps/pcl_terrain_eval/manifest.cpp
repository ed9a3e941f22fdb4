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
      Record r;
      Truth& t = r.truth;
      static_cast<sim::ManifestEntry&>(t) = sim::manifestEntryFromJson(io::parseJson(line));
      t.path = fs::path(t.file).is_absolute() ? t.file : (dir / t.file).string();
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
      p.status = given.status;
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
