#include "operator_files.h"

#include <pcl_terrain/common/json_input.h>
#include <pcl_terrain/common/text_file.h>

#include <nlohmann/json.hpp>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>
#include <stdexcept>

namespace pcl_terrain::apps {

namespace {

// Calls parse(object, line) for every non-blank, non-comment line; errors name FILE:LINE.
void forEachJsonLine(const std::string& path,
                     const std::function<void(const nlohmann::json&, int)>& parse) {
  // Regular files only (a FIFO given here would block forever), bounded in size.
  std::string all, error;
  if (!io::readTextFile(path, all, error))
    throw std::runtime_error(path + ": cannot open (" + error + ")");
  std::istringstream in(all);
  std::string text;
  int line = 0;
  while (std::getline(in, text)) {
    ++line;
    const auto first = text.find_first_not_of(" \t\r");
    if (first == std::string::npos || text[first] == '#') continue;
    nlohmann::json j;
    try {
      j = io::parseJson(text);
    } catch (const io::JsonInputError& e) {
      throw std::runtime_error(path + ":" + std::to_string(line) + ": " + e.what());
    }
    if (!j.is_object())
      throw std::runtime_error(path + ":" + std::to_string(line) + ": expected a JSON object");
    try {
      parse(j, line);
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(path + ":" + std::to_string(line) + ": " + e.what());
    }
  }
  if (in.bad()) throw std::runtime_error(path + ": read error");
}

void checkKeys(const nlohmann::json& j, const std::set<std::string>& allowed) {
  for (const auto& item : j.items())
    if (!allowed.count(item.key())) throw std::invalid_argument("unknown key '" + item.key() + "'");
}

std::string fileKey(const nlohmann::json& j) {
  if (!j.contains("file") || !j["file"].is_string() || j["file"].get<std::string>().empty())
    throw std::invalid_argument("\"file\" must be a non-empty string");
  return j["file"].get<std::string>();
}

// A number in (-limit, limit); 0 when the key is absent.
double bounded(const nlohmann::json& j, const char* key, double limit, const char* unit) {
  if (!j.contains(key)) return 0.0;
  if (!j[key].is_number())
    throw std::invalid_argument(std::string("\"") + key + "\" must be a number");
  const double v = j[key].get<double>();
  if (!std::isfinite(v) || std::abs(v) >= limit) {
    std::ostringstream s;
    s << "\"" << key << "\" must be finite and within (-" << limit << ", " << limit << ") " << unit;
    throw std::invalid_argument(s.str());
  }
  return v;
}

double angle(const nlohmann::json& j, const char* key) {
  return bounded(j, key, 90, "deg");
}

template <typename T>
void insertOnce(std::map<std::string, T>& entries, const std::string& key, T value) {
  if (!entries.emplace(key, std::move(value)).second)
    throw std::invalid_argument("frame '" + key + "' is listed twice");
}

}  // namespace

std::map<std::string, FrameAttitude> readAttitudeFile(const std::string& path) {
  std::map<std::string, FrameAttitude> out;
  forEachJsonLine(path, [&](const nlohmann::json& j, int line) {
    checkKeys(j, {"file", "roll_deg", "pitch_deg"});
    insertOnce(out, fileKey(j), FrameAttitude{angle(j, "roll_deg"), angle(j, "pitch_deg"), line});
  });
  return out;
}

std::map<std::string, OperatorAction> readTrainFile(const std::string& path) {
  std::map<std::string, OperatorAction> out;
  forEachJsonLine(path, [&](const nlohmann::json& j, int line) {
    checkKeys(j, {"file", "action", "conditions"});
    OperatorAction a;
    a.file = fileKey(j);
    a.line = line;
    if (!j.contains("action") || !j["action"].is_string() || j["action"].get<std::string>().empty())
      throw std::invalid_argument("\"action\" must be a non-empty string");
    a.action = j["action"].get<std::string>();
    if (j.contains("conditions")) {
      if (!j["conditions"].is_array())
        throw std::invalid_argument("\"conditions\" must be an array of strings");
      for (const auto& c : j["conditions"]) {
        if (!c.is_string())
          throw std::invalid_argument("\"conditions\" must be an array of strings");
        a.conditions.push_back(c.get<std::string>());
      }
    }
    insertOnce(out, a.file, a);
  });
  return out;
}

std::map<std::string, FrameOdometry> readOdometryFile(const std::string& path) {
  std::map<std::string, FrameOdometry> out;
  forEachJsonLine(path, [&](const nlohmann::json& j, int line) {
    checkKeys(j, {"file", "dx", "dy", "dyaw_deg"});
    insertOnce(out, fileKey(j),
               FrameOdometry{bounded(j, "dx", 100, "m"), bounded(j, "dy", 100, "m"),
                             bounded(j, "dyaw_deg", 180, "deg"), line});
  });
  return out;
}

template <typename T>
std::optional<std::string> keyFor(const std::map<std::string, T>& entries,
                                  const std::string& frame) {
  if (entries.count(frame)) return frame;
  const std::string name = std::filesystem::path(frame).filename().string();
  if (entries.count(name)) return name;
  return std::nullopt;
}

template std::optional<std::string> keyFor(const std::map<std::string, FrameAttitude>&,
                                           const std::string&);
template std::optional<std::string> keyFor(const std::map<std::string, FrameOdometry>&,
                                           const std::string&);
template std::optional<std::string> keyFor(const std::map<std::string, OperatorAction>&,
                                           const std::string&);

}  // namespace pcl_terrain::apps
