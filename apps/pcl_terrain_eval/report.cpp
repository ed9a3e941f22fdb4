#include "report.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <sstream>

namespace pcl_terrain::apps {
namespace {

using nlohmann::json;

// Rates over the snapshots a method classified (truth valid, status ok); the rest are "excluded"
// like the seed's Table 3.
json stats(const std::vector<const Record*>& rs, const std::string& method) {
  std::size_t n = 0, excluded = 0, success = 0, fn = 0, fp = 0, cls = 0;
  double ms = 0;
  std::vector<double> times, points;
  for (const Record* r : rs) {
    const auto it = r->predictions.find(method);
    if (!r->truth.valid || it == r->predictions.end() || !it->second.ok()) {
      ++excluded;
      continue;
    }
    const Prediction& p = it->second;
    ++n;
    success += p.passable == r->truth.passable;
    fn += r->truth.passable && !p.passable;
    fp += !r->truth.passable && p.passable;
    cls += p.terrain_class == r->truth.terrain_class;
    ms += p.time_ms;
    times.push_back(p.time_ms);
    points.push_back(static_cast<double>(p.points));
  }
  const double d = n ? static_cast<double>(n) : 1.0;
  return {{"snapshots", rs.size()},     {"evaluated", n},
          {"excluded", excluded},       {"success", success / d},
          {"false_negative", fn / d},   {"false_positive", fp / d},
          {"class_rate", cls / d},      {"mean_ms", ms / d},
          {"median_ms", median(times)}, {"median_points", median(points)}};
}

template <typename Key>
std::vector<std::pair<std::string, std::vector<const Record*>>> groupBy(
    const std::vector<Record>& records, Key key) {
  std::vector<std::pair<std::string, std::vector<const Record*>>> groups;
  for (const auto& r : records) {
    const std::string k = key(r);
    auto it =
        std::find_if(groups.begin(), groups.end(), [&](const auto& g) { return g.first == k; });
    if (it == groups.end())
      groups.push_back({k, {&r}});
    else
      it->second.push_back(&r);
  }
  return groups;
}

std::string majorityLabel(const std::vector<const Record*>& rs) {
  std::map<std::string, int> votes;
  for (const Record* r : rs)
    if (r->truth.valid) votes[toString(r->truth.terrain_class)]++;
  std::string best = "none";
  int n = 0;
  for (const auto& [k, v] : votes)
    if (v > n) {
      best = k;
      n = v;
    }
  return best;
}

bool isPlanetary(const std::string& scene) {
  return scene == "regolith" || scene == "rocks" || scene == "crater_rim";
}

json confusion(const std::vector<Record>& records, const std::string& method) {
  const TerrainClass order[] = {TerrainClass::Floor, TerrainClass::Ramp, TerrainClass::Plateau,
                                TerrainClass::Canyon, TerrainClass::Obstacle};
  json rows = json::array();
  for (TerrainClass t : order) {
    json row = {{"truth", toString(t)}};
    std::map<std::string, int> counts;
    for (const auto& r : records) {
      if (!r.truth.valid || r.truth.terrain_class != t) continue;
      const auto it = r.predictions.find(method);
      if (it == r.predictions.end() || !it->second.ok())
        counts["excluded"]++;
      else
        counts[toString(it->second.terrain_class)]++;
    }
    for (TerrainClass p : order) row[toString(p)] = counts[toString(p)];
    row["excluded"] = counts["excluded"];
    rows.push_back(row);
  }
  return {{"method", method}, {"rows", rows}};
}

std::string pct(const json& v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3f", v.get<double>());
  return b;
}
std::string num(const json& v, const char* fmt = "%.1f") {
  char b[32];
  std::snprintf(b, sizeof b, fmt, v.get<double>());
  return b;
}

}  // namespace

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

json buildReport(const std::vector<Record>& records, const ReportSpec& spec) {
  json rep;
  rep["methods"] = spec.methods;
  rep["drive_method"] = spec.drive_method;
  rep["fine_method"] = spec.fine_method;
  std::vector<const Record*> all;
  for (const auto& r : records) all.push_back(&r);
  for (const auto& m : spec.methods) rep["overall"][m] = stats(all, m);
  // Table 4: per dataset, drivability.
  std::vector<std::string> drive = {spec.drive_method};
  if (!spec.baseline.empty()) drive.push_back(spec.baseline);
  for (const auto& [name, rs] : groupBy(records, [](const Record& r) { return r.truth.dataset; })) {
    json row = {{"dataset", name}, {"sensor", rs.front()->truth.sensor}};
    for (const auto& m : drive) row[m] = stats(rs, m);
    rep["table4"].push_back(row);
  }
  // Tables 7/8: per scene tag, class rate per method, grouped by sensor.
  for (const auto& [sensor, rs_sensor] :
       groupBy(records, [](const Record& r) { return r.truth.sensor; })) {
    std::vector<Record> subset;
    for (const Record* r : rs_sensor) subset.push_back(*r);
    json table = {{"sensor", sensor}};
    for (const auto& [tag, rs] : groupBy(subset, [](const Record& r) { return r.truth.tag; })) {
      json row = {{"tag", tag}, {"label", majorityLabel(rs)}};
      for (const auto& m : spec.methods) row[m] = stats(rs, m);
      table["rows"].push_back(row);
    }
    json avg;
    for (const auto& m : spec.methods) avg[m] = stats(rs_sensor, m);
    table["average"] = avg;
    rep["tables78"].push_back(table);
  }
  // Seed 001 Table 1: the planetary terrains.
  std::vector<Record> planetary;
  for (const auto& r : records)
    if (isPlanetary(r.truth.scene)) planetary.push_back(r);
  const std::map<std::string, std::string> terrain = {
      {"regolith", "A"}, {"rocks", "B"}, {"crater_rim", "C"}};
  for (const auto& [scene, rs] :
       groupBy(planetary, [](const Record& r) { return r.truth.scene; })) {
    json row = {{"terrain", terrain.at(scene)}, {"scene", scene}, {"label", majorityLabel(rs)}};
    row[spec.fine_method] = stats(rs, spec.fine_method);
    if (!spec.baseline.empty()) row[spec.baseline] = stats(rs, spec.baseline);
    rep["table1"].push_back(row);
  }
  rep["confusion"].push_back(confusion(records, spec.fine_method));
  if (!spec.baseline.empty()) rep["confusion"].push_back(confusion(records, spec.baseline));
  return rep;
}

std::string toMarkdown(const json& rep) {
  std::ostringstream o;
  const auto methods = rep["methods"].get<std::vector<std::string>>();
  o << "## Overall\n\n| method | evaluated | excluded | drivability success | 5-class accuracy | "
       "mean ms |\n|---|---|---|---|---|---|\n";
  for (const auto& m : methods) {
    const auto& s = rep["overall"][m];
    o << "| " << m << " | " << s["evaluated"] << " | " << s["excluded"] << " | "
      << pct(s["success"]) << " | " << pct(s["class_rate"]) << " | " << num(s["mean_ms"], "%.2f")
      << " |\n";
  }
  if (rep.contains("table4")) {
    const std::string dm = rep["drive_method"];
    std::vector<std::string> drive = {dm};
    for (const auto& [k, v] : rep["table4"][0].items())
      if (k != "dataset" && k != "sensor" && k != dm) drive.push_back(k);
    o << "\n## Table 4 (seed 000): drivability per dataset\n\n| dataset | sensor | snapshots | "
         "excluded |";
    for (const auto& m : drive) o << " " << m << " success | FN | FP | ms |";
    o << "\n|---|---|---|---|";
    for (std::size_t i = 0; i < drive.size(); ++i) o << "---|---|---|---|";
    o << "\n";
    for (const auto& row : rep["table4"]) {
      o << "| " << row["dataset"].get<std::string>() << " | " << row["sensor"].get<std::string>()
        << " | " << row[dm]["snapshots"] << " | " << row[dm]["excluded"] << " |";
      for (const auto& m : drive)
        o << " " << pct(row[m]["success"]) << " | " << pct(row[m]["false_negative"]) << " | "
          << pct(row[m]["false_positive"]) << " | " << num(row[m]["mean_ms"], "%.2f") << " |";
      o << "\n";
    }
  }
  if (rep.contains("tables78")) {
    for (const auto& t : rep["tables78"]) {
      const std::string sensor = t["sensor"];
      const std::string title = sensor == "stereo_stoc" ? "Table 7 (seed 000, stereo)"
                                : sensor == "sr3000"    ? "Table 8 (seed 000, ToF)"
                                                        : "Per scene";
      o << "\n## " << title << ": class rate per scene, sensor " << sensor
        << "\n\n| scene | label | n |";
      for (const auto& m : methods) o << " " << m << " rate | ms |";
      o << "\n|---|---|---|";
      for (std::size_t i = 0; i < methods.size(); ++i) o << "---|---|";
      o << "\n";
      for (const auto& row : t["rows"]) {
        o << "| " << row["tag"].get<std::string>() << " | " << row["label"].get<std::string>()
          << " | " << row[methods[0]]["evaluated"] << " |";
        for (const auto& m : methods)
          o << " " << num(row[m]["class_rate"], "%.2f") << " | " << num(row[m]["mean_ms"], "%.1f")
            << " |";
        o << "\n";
      }
      o << "| average | | " << t["average"][methods[0]]["evaluated"] << " |";
      for (const auto& m : methods)
        o << " " << num(t["average"][m]["class_rate"], "%.2f") << " | "
          << num(t["average"][m]["mean_ms"], "%.1f") << " |";
      o << "\n";
    }
  }
  if (rep.contains("table1")) {
    const std::string fm = rep["fine_method"];
    o << "\n## Table 1 (seed 001): planetary terrains\n\n| terrain | scene | label | n | " << fm
      << " correctness [%] | class [%] | median ms | median #points |";
    const bool base = rep["table1"][0].contains("ransac");
    if (base) o << " ransac correctness [%] | median ms |";
    o << "\n|---|---|---|---|---|---|---|---|" << (base ? "---|---|" : "") << "\n";
    for (const auto& row : rep["table1"]) {
      const auto& s = row[fm];
      o << "| " << row["terrain"].get<std::string>() << " | " << row["scene"].get<std::string>()
        << " | " << row["label"].get<std::string>() << " | " << s["evaluated"] << " | "
        << num(json(100 * s["success"].get<double>()), "%.0f") << " | "
        << num(json(100 * s["class_rate"].get<double>()), "%.0f") << " | "
        << num(s["median_ms"], "%.3f") << " | " << num(s["median_points"], "%.0f") << " |";
      if (base)
        o << " " << num(json(100 * row["ransac"]["success"].get<double>()), "%.0f") << " | "
          << num(row["ransac"]["median_ms"], "%.3f") << " |";
      o << "\n";
    }
  }
  if (rep.contains("fit")) {
    const auto& f = rep["fit"];
    o << "\n## --fit: thresholds searched on the train split (" << f["combinations"]
      << " combinations, " << num(f["resolution_deg"], "%g") << " deg"
      << (f.value("extensions", false) ? ", with the run's departures from the seed" : "")
      << ")\n\n| thresholds | t_m | t_h | t_n | t_p | obstacle check share | train 5-class | train "
         "drivability | test 5-class | test drivability | test n "
         "|\n|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const char* k : {"paper", "extended", "fitted"}) {
      if (!f.contains(k)) continue;
      const auto& c = f[k];
      // With departures the "paper" row is the paper's thresholds with them, but without the check.
      const std::string name = std::string(k) == "paper" && f.value("extensions", false)
                                   ? "paper thresholds, no check"
                                   : k;
      o << "| " << name << " | " << num(c["t_m"], "%.3f") << " | " << num(c["t_h"], "%.3f") << " | "
        << c["t_n"] << " | " << num(c["t_p"], "%.3f") << " | "
        << (c["obstacle_share"].is_null() ? std::string("off") : num(c["obstacle_share"], "%.2f"))
        << " | " << pct(c["train_class_accuracy"]) << " | " << pct(c["train_drivability"]) << " | "
        << pct(c["test_class_accuracy"]) << " | " << pct(c["test_drivability"]) << " | "
        << c["test_snapshots"] << " |\n";
    }
  }
  for (const auto& c : rep["confusion"]) {
    o << "\n## Confusion matrix, " << c["method"].get<std::string>()
      << " (rows: truth, columns: predicted)\n\n| truth | floor | ramp | plateau | canyon | "
         "obstacle | excluded |\n|---|---|---|---|---|---|---|\n";
    for (const auto& row : c["rows"])
      o << "| " << row["truth"].get<std::string>() << " | " << row["floor"] << " | " << row["ramp"]
        << " | " << row["plateau"] << " | " << row["canyon"] << " | " << row["obstacle"] << " | "
        << row["excluded"] << " |\n";
  }
  return o.str();
}

std::string toCsv(const std::vector<Record>& records, const ReportSpec& spec) {
  std::ostringstream o;
  o << "file,dataset,scene,tag,sensor,truth_valid,truth_class,truth_passable,method,status,class,"
       "passable,time_ms,points,"
       "floor_share,max_share,peak_bins,inclination_deg,step_m,off_plane_share,by_check\n";
  for (const auto& r : records)
    for (const auto& m : spec.methods) {
      const auto it = r.predictions.find(m);
      const Prediction p = it == r.predictions.end() ? Prediction{} : it->second;
      o << r.truth.file << "," << r.truth.dataset << "," << r.truth.scene << ",\"" << r.truth.tag
        << "\"," << r.truth.sensor << "," << r.truth.valid << "," << toString(r.truth.terrain_class)
        << "," << r.truth.passable << "," << m << "," << p.statusName() << ","
        << (p.ok() ? toString(p.terrain_class) : "") << "," << p.passable << "," << p.time_ms << ","
        << p.points << "," << p.floor_share << "," << p.max_share << "," << p.peak_bins << ","
        << p.inclination_deg << "," << p.step_m << "," << p.off_plane_share << "," << p.by_check
        << "\n";
    }
  return o.str();
}

}  // namespace pcl_terrain::apps
