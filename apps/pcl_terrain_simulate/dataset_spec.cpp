#include "dataset_spec.h"

#include <pcl_terrain/common/angles.h>
#include <pcl_terrain/sim/scene_library.h>
#include <pcl_terrain/sim/sensor_model.h>

#include <cmath>
#include <cstdint>
#include <map>
#include <stdexcept>

namespace pcl_terrain::apps {

using nlohmann::json;

namespace {
double numberOr(const json& j, const char* key, double fallback, const std::string& where) {
  if (!j.contains(key)) return fallback;
  if (!j[key].is_number()) throw std::invalid_argument(where + ": '" + key + "' must be a number");
  return j[key].get<double>();
}

// The spec's seed: a whole number in [0, 2^64). Read as an integer when JSON holds one, and a
// float only when it is whole and in range: casting a larger double is undefined behaviour (a
// fuzzer found "seed": 7e30).
std::uint64_t seedOf(const json& spec) {
  if (!spec.contains("seed")) return 1;
  const json& s = spec["seed"];
  if (s.is_number_unsigned()) return s.get<std::uint64_t>();
  if (s.is_number_integer() && s.get<std::int64_t>() >= 0)
    return static_cast<std::uint64_t>(s.get<std::int64_t>());
  if (s.is_number_float()) {
    const double v = s.get<double>();
    if (v >= 0.0 && v < 18446744073709551616.0 && v == std::floor(v))
      return static_cast<std::uint64_t>(v);
  }
  throw std::invalid_argument("spec: 'seed' must be a whole number from 0 to 2^64 - 1");
}

}  // namespace

std::string drawParam(const std::string& where, const json& v, sim::Rng& rng) {
  if (v.is_number()) return json(v.get<double>()).dump();
  if (v.is_string()) return v.get<std::string>();
  if (v.is_array() && v.size() == 2 && v[0].is_number() && v[1].is_number()) {
    const double a = v[0].get<double>(), b = v[1].get<double>();
    if (b < a) throw std::invalid_argument(where + ": range [min, max] has max < min");
    return json(rng.uniform(a, b)).dump();
  }
  throw std::invalid_argument(where + ": a parameter must be a number, a string or [min, max]");
}

std::vector<DatasetEntry> parseDatasetSpec(const json& spec, double scale, std::uint64_t& seed) {
  if (!spec.is_object() || !spec.contains("datasets") || !spec["datasets"].is_array())
    throw std::invalid_argument("spec: needs an object with a 'datasets' array");
  seed = seedOf(spec);
  std::vector<DatasetEntry> out;
  for (std::size_t i = 0; i < spec["datasets"].size(); ++i) {
    const json& d = spec["datasets"][i];
    const std::string where = "spec: datasets[" + std::to_string(i) + "]";
    if (!d.contains("name") || !d["name"].is_string())
      throw std::invalid_argument(where + ": needs a 'name'");
    DatasetEntry e;
    e.name = d["name"];
    // The name is a folder under -o: it must not climb out of it or hide in it.
    if (e.name.empty() || e.name.size() > 100 || e.name[0] == '.' ||
        e.name.find_first_not_of(
            "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-.") !=
            std::string::npos)
      throw std::invalid_argument(
          where + ": name '" + e.name +
          "' must be 1-100 characters of letters, digits, '_', '-' or '.', not starting with '.'");
    const std::string w = "spec: dataset '" + e.name + "'";
    e.sensor = d.value("sensor", "sr3000");
    sim::makeSensor(e.sensor);  // throws naming an unknown sensor
    e.description = d.value("description", "");
    const json m = d.value("mount", json::object());
    const SensorMount defaults;
    e.mount.height = numberOr(m, "height_m", defaults.height, w + " mount");
    e.mount.forward = numberOr(m, "forward_m", defaults.forward, w + " mount");
    e.mount.pitch = deg2rad(numberOr(m, "pitch_deg", rad2deg(defaults.pitch), w + " mount"));
    e.mount.roll = deg2rad(numberOr(m, "roll_deg", rad2deg(defaults.roll), w + " mount"));
    e.mount.yaw = deg2rad(numberOr(m, "yaw_deg", rad2deg(defaults.yaw), w + " mount"));
    try {
      e.mount.validate();
    } catch (const std::invalid_argument& ex) {
      throw std::invalid_argument(w + ": " + ex.what());
    }
    const json sun = d.value("sunlight", json::object());
    e.sun_probability = numberOr(sun, "probability", 0.0, w + " sunlight");
    e.sun_min = numberOr(sun, "min", 0.0, w + " sunlight");
    e.sun_max = numberOr(sun, "max", e.sun_min, w + " sunlight");
    if (e.sun_probability < 0 || e.sun_probability > 1 || e.sun_min < 0 || e.sun_max > 1 ||
        e.sun_max < e.sun_min)
      throw std::invalid_argument(
          w + ": sunlight probability/min/max must be in [0, 1] with min <= max");
    if (!d.contains("scenes") || !d["scenes"].is_array())
      throw std::invalid_argument(w + ": needs a 'scenes' array");
    for (std::size_t k = 0; k < d["scenes"].size(); ++k) {
      const json& s = d["scenes"][k];
      const std::string ws = w + " scenes[" + std::to_string(k) + "]";
      if (!s.contains("scene") || !s["scene"].is_string())
        throw std::invalid_argument(ws + ": needs a 'scene' name");
      SceneEntry se;
      se.scene = s["scene"];
      se.tag = s.value("tag", se.scene);
      const double c = numberOr(s, "count", 1, ws);
      if (!(c >= 0) || c * scale > 1e6)
        throw std::invalid_argument(ws + ": count must be in [0, 1e6] (after --scale)");
      se.count = static_cast<std::size_t>(std::max(1.0, std::round(c * scale)));
      se.params = s.value("params", json::object());
      if (!se.params.is_object()) throw std::invalid_argument(ws + ": 'params' must be an object");
      // Build once with the range midpoints so unknown scenes/parameters fail before any output.
      sim::Rng probe(0, 0);
      std::map<std::string, std::string> p;
      for (auto it = se.params.begin(); it != se.params.end(); ++it)
        p[it.key()] = drawParam(ws + " '" + it.key() + "'", it.value(), probe);
      try {
        sim::makeScene(se.scene, p, 0);
      } catch (const std::invalid_argument& ex) {
        throw std::invalid_argument(ws + ": " + ex.what());
      }
      e.scenes.push_back(se);
    }
    out.push_back(e);
  }
  return out;
}

}  // namespace pcl_terrain::apps
