#include "dem_report.h"

#include "report.h"

#include <pcl_terrain/hough/decision_thresholds.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace pcl_terrain::apps {
namespace {

using nlohmann::json;

const char* const kKinds[] = {"floor", "ramp", "step", "obstacle"};

// Drivability and class agreement of one method (prediction key) over the records.
json rates(const std::vector<const Record*>& rs, const std::string& key) {
  std::size_t n = 0, ok = 0, cls = 0, whole = 0, drivable = 0;
  std::vector<double> ms, points;
  for (const Record* r : rs) {
    const auto it = r->predictions.find(key);
    if (!r->truth.valid || it == r->predictions.end() || !it->second.ok()) continue;
    ++n;
    ok += it->second.passable == r->truth.passable ? 1 : 0;
    cls += it->second.terrain_class == r->truth.terrain_class ? 1 : 0;
    whole += it->second.whole_view ? 1 : 0;
    drivable += r->truth.passable ? 1 : 0;
    ms.push_back(it->second.time_ms);
    points.push_back(static_cast<double>(it->second.points));
  }
  const auto [lo, hi] = wilsonInterval(ok, n);
  const double d = n ? static_cast<double>(n) : 1.0;
  return {{"snapshots", rs.size()},
          {"evaluated", n},
          {"success", ok / d},
          {"ci95", {lo, hi}},
          {"class_rate", cls / d},
          {"whole_view", whole},
          {"all_drivable", drivable / d},
          {"median_ms", median(ms)},
          {"median_points", median(points)}};
}

json entry(const std::vector<const Record*>& dem, const std::string& method,
           const std::string& preset, const std::string& key) {
  const json all = rates(dem, key);
  json e = {{"method", method},
            {"preset", preset},
            {"snapshots", all["snapshots"]},
            {"evaluated", all["evaluated"]},
            {"drivability_accuracy", all["success"]},
            {"ci95", all["ci95"]},
            {"class_accuracy", all["class_rate"]},
            {"whole_view", all["whole_view"]},
            {"all_drivable", all["all_drivable"]}};
  for (const char* kind : kKinds) {
    std::vector<const Record*> rs;
    for (const Record* r : dem)
      if (r->truth.tag == kind) rs.push_back(r);
    json k = rates(rs, key);
    e["per_kind"][kind] = k;
  }
  return e;
}

std::string fmt(const char* f, double v) {
  char b[32];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

std::string percent(const json& v) {
  return fmt("%.0f", 100.0 * v.get<double>());
}

}  // namespace

const std::vector<std::string>& demPresets() {
  // The DEM table's order: the planetary setting first, the one seed 001 measured.
  static const std::vector<std::string> presets = {toString(HoughPreset::Planetary),
                                                   toString(HoughPreset::Paper),
                                                   toString(HoughPreset::Extended)};
  return presets;
}

std::string demMethodKey(const std::string& method, const std::string& preset) {
  return method + " " + preset;
}

std::pair<double, double> wilsonInterval(std::size_t k, std::size_t n) {
  if (n == 0) return {0.0, 1.0};
  const double z = 1.959963984540054, nn = static_cast<double>(n);
  const double p = static_cast<double>(k) / nn, z2 = z * z;
  const double centre = (p + z2 / (2 * nn)) / (1 + z2 / nn);
  const double half = z * std::sqrt(p * (1 - p) / nn + z2 / (4 * nn * nn)) / (1 + z2 / nn);
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

json demReport(const std::vector<Record>& records, const std::vector<std::string>& hough_methods,
               bool baseline, const std::string& tag, bool plane) {
  std::vector<const Record*> dem;
  for (const auto& r : records)
    if (isDemRecord(r)) dem.push_back(&r);
  json out = json::array();
  if (dem.empty()) return out;
  for (const auto& m : hough_methods)
    for (const auto& p : demPresets()) out.push_back(entry(dem, m, p + tag, demMethodKey(m, p)));
  if (baseline) out.push_back(entry(dem, "ransac", tag, "ransac"));
  if (plane) out.push_back(entry(dem, "plane", tag, "plane"));
  return out;
}

std::string demMarkdown(const json& dem, const std::string& fine_method) {
  if (!dem.is_array() || dem.empty()) return "";
  std::ostringstream o;
  o << "\n## DEM snapshots (docs/DEM.md): drivability against the DEM truth\n\n"
       "| method | preset | n | drivability [%] | 95 % CI [%] | all drivable [%] | 5-class [%] |";
  for (const char* k : kKinds) o << " " << k << " [%] (n) |";
  o << "\n|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& e : dem) {
    o << "| " << e["method"].get<std::string>() << " | " << e["preset"].get<std::string>() << " | "
      << e["evaluated"] << " | " << percent(e["drivability_accuracy"]) << " | "
      << percent(e["ci95"][0]) << "-" << percent(e["ci95"][1]) << " | "
      << percent(e["all_drivable"]) << " | " << percent(e["class_accuracy"]) << " |";
    for (const char* k : kKinds) {
      const auto& s = e["per_kind"][k];
      o << " " << (s["evaluated"].get<std::size_t>() ? percent(s["success"]) : std::string("-"))
        << " (" << s["evaluated"] << ") |";
    }
    o << "\n";
  }
  // Seed 001's Table 1 layout: one row per terrain kind, at the finest resolution (as the seed's
  // Table 1) for each preset, and the baseline.
  for (const auto& e : dem) {
    if (e["method"] != fine_method && e["method"] != "ransac" && e["method"] != "plane") continue;
    o << "\n### Table 1 layout (seed 001), " << e["method"].get<std::string>()
      << (e["preset"].get<std::string>().empty() ? "" : " " + e["preset"].get<std::string>())
      << "\n\n| terrain | n | correctness [%] | 95 % CI [%] | median time [msec] | median "
         "#points |\n|---|---|---|---|---|---|\n";
    for (const char* k : kKinds) {
      const auto& s = e["per_kind"][k];
      if (s["evaluated"].get<std::size_t>() == 0) continue;
      o << "| " << k << " | " << s["evaluated"] << " | " << percent(s["success"]) << " | "
        << percent(s["ci95"][0]) << "-" << percent(s["ci95"][1]) << " | "
        << fmt("%.3f", s["median_ms"].get<double>()) << " | "
        << fmt("%.0f", s["median_points"].get<double>()) << " |\n";
    }
  }
  return o.str();
}

}  // namespace pcl_terrain::apps
