/// \file detector_set_json.cpp
/// \brief The detector file: every key checked, every error naming the file, detector and key.

#include "json_file.h"

#include <pcl_terrain/driving/detector_set.h>

#include <cmath>
#include <set>

namespace pcl_terrain {

namespace {

using nlohmann::json;
constexpr const char* kFormat = "pcl_terrain.detectors";
// Bounds of the file's numbers: a height threshold beyond 100 m or a region or footprint beyond
// 1000 cells (90 m at the default cell) is a typing mistake, not a robot.
constexpr double kMaxHeight = 100.0;  // [m]
constexpr double kMaxCells = 1000.0;  // [cells]

/// Reads the keys of one JSON object, each with its range, and names the object in every error.
class KeyReader {
 public:
  KeyReader(const json& j, std::string where) : j_(j), where_(std::move(where)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& reason) const {
    throw DrivingFileError(where_ + ": key '" + key + "' " + reason);
  }
  /// A finite number in [lo, hi] (open at lo if lo_open), or `fallback` if the key is absent.
  double number(const char* key, double fallback, double lo, double hi,
                bool lo_open = false) const {
    if (!j_.contains(key)) return fallback;
    const json& v = j_[key];
    if (!v.is_number()) fail(key, "must be a number");
    const double x = v.get<double>();
    if (!std::isfinite(x) || x < lo || x > hi || (lo_open && x == lo))
      fail(key, "is " + v.dump() + ", must be in " + (lo_open ? "(" : "[") + num(lo) + ", " +
                    num(hi) + "]");
    return x;
  }
  int integer(const char* key, int fallback, int lo, int hi) const {
    if (!j_.contains(key)) return fallback;
    const json& v = j_[key];
    if (!v.is_number_integer()) fail(key, "must be an integer");
    const long long x = driving_detail::saturatedInteger(v);
    if (x < lo || x > hi)
      fail(key, "is " + v.dump() + ", must be in [" + std::to_string(lo) + ", " +
                    std::to_string(hi) + "]");
    return static_cast<int>(x);
  }
  bool boolean(const char* key, bool fallback) const {
    if (!j_.contains(key)) return fallback;
    if (!j_[key].is_boolean()) fail(key, "must be true or false");
    return j_[key].get<bool>();
  }
  std::string string(const char* key) const {
    if (!j_.contains(key)) fail(key, "is missing");
    if (!j_[key].is_string()) fail(key, "must be a string");
    return j_[key].get<std::string>();
  }
  /// A [min, max] pair of finite numbers with min < max.
  std::pair<double, double> range(const json& obj, const char* key) const {
    const std::string k = std::string("region.") + key;
    if (!obj.contains(key)) fail(k, "is missing");
    const json& v = obj[key];
    if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
      fail(k, "must be [min, max] in cells");
    const double a = v[0].get<double>(), b = v[1].get<double>();
    if (!(std::abs(a) <= kMaxCells && std::abs(b) <= kMaxCells))
      fail(k, "is " + v.dump() + ", must lie in [" + num(-kMaxCells) + ", " + num(kMaxCells) +
                  "] cells");
    if (!(a < b)) fail(k, "is " + v.dump() + ", needs min < max");
    return {a, b};
  }
  const std::string& where() const { return where_; }

 private:
  static std::string num(double x) { return json(x).dump(); }
  const json& j_;
  std::string where_;
};

BlockPattern patternFromName(const std::string& name, const KeyReader& keys) {
  if (const std::optional<BlockPattern> p = fromString<BlockPattern>(name)) return *p;
  keys.fail("pattern", "is '" + name + "', not one of " + enumNameList<BlockPattern>());
}

/// The thresholds a pattern reads. All are required: a detector file states every number its
/// detectors use, so a file means the same whatever defaults a later build has.
std::vector<std::string> patternThresholds(BlockPattern p) {
  switch (p) {
    case BlockPattern::TallBlock:
    case BlockPattern::Hole:
      return {"min_rise", "min_neighbours"};
    case BlockPattern::Gap:
      return {"axis", "low_height", "min_cells", "max_cells", "missing_is_low"};
    case BlockPattern::Ridge:
    case BlockPattern::Rut:
      return {"min_rise", "min_length", "max_angle_deg"};
    case BlockPattern::HighBlock:
      return {"min_height"};
    case BlockPattern::StepUp:
    case BlockPattern::StepDown:
      return {"min_step", "min_blocks"};
    case BlockPattern::Unobserved:
      return {"min_share"};
  }
  return {};
}

/// Every key a detector of the pattern may have (any other is a mistake worth reporting).
std::vector<std::string> patternKeys(BlockPattern p) {
  std::vector<std::string> keys = {"name", "pattern", "region", "comment"};
  for (const std::string& k : patternThresholds(p)) keys.push_back(k);
  return keys;
}

void checkThresholdsPresent(const json& j, BlockPattern p, const KeyReader& keys) {
  const std::vector<std::string> needed = patternThresholds(p);
  std::string list;
  for (const std::string& k : needed) list += (list.empty() ? "" : ", ") + k;
  for (const std::string& k : needed)
    if (!j.contains(k))
      keys.fail(k, "is missing (pattern " + std::string(toString(p)) + " needs " + list + ")");
}

BlockFeatureDetector detectorFromJson(const json& j, const std::string& where) {
  if (!j.is_object()) throw DrivingFileError(where + ": must be an object");
  const KeyReader keys(j, where);
  BlockFeatureDetector d;
  d.name = keys.string("name");
  const std::string at = where + " ('" + d.name + "')";
  const KeyReader named(j, at);
  d.pattern = patternFromName(named.string("pattern"), named);
  driving_detail::checkKeys(j, patternKeys(d.pattern),
                            at + " (pattern " + toString(d.pattern) + ")");
  checkThresholdsPresent(j, d.pattern, named);
  if (j.contains("comment") && !j["comment"].is_string()) named.fail("comment", "must be a string");
  if (!j.contains("region") || !j["region"].is_object())
    named.fail("region", "must be {\"forward\": [min, max], \"left\": [min, max]}");
  driving_detail::checkKeys(j["region"], {"forward", "left"}, at + ": region");
  const auto f = named.range(j["region"], "forward");
  const auto l = named.range(j["region"], "left");
  d.region = {f.first, f.second, l.first, l.second};
  d.min_rise = named.number("min_rise", d.min_rise, 0.0, kMaxHeight, true);
  d.min_neighbours = named.integer("min_neighbours", d.min_neighbours, 1, 8);
  if (j.contains("axis")) {
    const std::string axis = named.string("axis");
    if (axis != "forward" && axis != "left")
      named.fail("axis", "is '" + axis + "', must be \"forward\" or \"left\"");
    d.axis = axis == "forward" ? BlockAxis::Forward : BlockAxis::Left;
  }
  d.low_height = named.number("low_height", d.low_height, -kMaxHeight, kMaxHeight);
  d.min_cells = named.integer("min_cells", d.min_cells, 1, 1000);
  d.max_cells = named.integer("max_cells", d.max_cells, 1, 1000);
  if (d.max_cells < d.min_cells) named.fail("max_cells", "is smaller than min_cells");
  d.missing_is_low = named.boolean("missing_is_low", d.missing_is_low);
  d.min_length = named.integer("min_length", d.min_length, 1, 1000);
  d.max_angle_deg = named.number("max_angle_deg", d.max_angle_deg, 0.0, 45.0);
  d.min_height = named.number("min_height", d.min_height, -kMaxHeight, kMaxHeight);
  d.min_step = named.number("min_step", d.min_step, 0.0, kMaxHeight, true);
  d.min_blocks = named.integer("min_blocks", d.min_blocks, 1, 1000000);
  d.min_share = named.number("min_share", d.min_share, 0.0, 1.0);
  return d;
}

}  // namespace

DetectorSet DetectorSet::fromJson(const json& j, const std::string& source) {
  driving_detail::checkFormat(j, kFormat, kFormatVersion, source);
  driving_detail::checkKeys(
      j, {"format", "version", "comment", "robot", "min_confidence", "numbers", "detectors"},
      source);
  DetectorSet set;
  const KeyReader top(j, source);
  if (j.contains("robot")) {
    const json& r = j["robot"];
    if (!r.is_object()) top.fail("robot", "must be an object");
    driving_detail::checkKeys(r, {"length_cells", "width_cells", "centre_forward_cells"},
                              source + ": robot");
    const KeyReader robot(r, source + ": robot");
    RobotFootprint fp;
    fp.length_cells = robot.number("length_cells", fp.length_cells, 0.0, kMaxCells, true);
    fp.width_cells = robot.number("width_cells", fp.width_cells, 0.0, kMaxCells, true);
    fp.centre_forward_cells =
        robot.number("centre_forward_cells", fp.centre_forward_cells, -kMaxCells, kMaxCells);
    set.setFootprint(fp);
  }
  set.setMinConfidence(top.number("min_confidence", 0.0, 0.0, 1.0));
  std::set<std::string> numbers;
  if (j.contains("numbers")) {
    if (!j["numbers"].is_array()) top.fail("numbers", "must be an array of names");
    for (const json& n : j["numbers"]) {
      if (!n.is_string() || n.get<std::string>().empty())
        top.fail("numbers", "must hold non-empty strings, has " + n.dump());
      if (!numbers.insert(n.get<std::string>()).second)
        top.fail("numbers", "names '" + n.get<std::string>() + "' twice");
      set.numbers_.push_back(n.get<std::string>());
    }
  }
  if (!j.contains("detectors") || !j["detectors"].is_array())
    top.fail("detectors", "must be an array");
  for (std::size_t i = 0; i < j["detectors"].size(); ++i) {
    const std::string where = source + ": detector " + std::to_string(i);
    BlockFeatureDetector d = detectorFromJson(j["detectors"][i], where);
    if (numbers.count(d.name))
      throw DrivingFileError(where + " ('" + d.name + "'): key 'name' is also a number's name");
    try {
      set.addDetector(d);
    } catch (const std::invalid_argument& e) {
      throw DrivingFileError(where + ": key 'name': " + e.what());
    }
  }
  return set;
}

DetectorSet DetectorSet::load(const std::string& path) {
  return fromJson(driving_detail::readJsonFile(path), path);
}

}  // namespace pcl_terrain
