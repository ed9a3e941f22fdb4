#include "dataset_runner.h"

#include "snapshot_writer.h"

#include <pcl_terrain/common/angles.h>
#include <pcl_terrain/common/atomic_write.h>
#include <pcl_terrain/common/json_input.h>
#include <pcl_terrain/common/json_lines.h>
#include <pcl_terrain/common/text_file.h>
#include <pcl_terrain/sim/random.h>
#include <pcl_terrain/sim/scene_library.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>

namespace pcl_terrain::apps {
namespace {

using nlohmann::json;

// A parameter is a value or a [min, max] range drawn per snapshot.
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

double numberOr(const json& j, const char* key, double fallback, const std::string& where) {
  if (!j.contains(key)) return fallback;
  if (!j[key].is_number()) throw std::invalid_argument(where + ": '" + key + "' must be a number");
  return j[key].get<double>();
}

struct SceneEntry {
  std::string scene, tag;
  std::size_t count = 0;
  json params = json::object();
};

struct DatasetEntry {
  std::string name, sensor, description;
  SensorMount mount;
  double sun_probability = 0.0, sun_min = 0.0, sun_max = 0.0;
  std::vector<SceneEntry> scenes;
};

std::vector<DatasetEntry> parseSpec(const json& spec, double scale, std::uint64_t& seed) {
  if (!spec.is_object() || !spec.contains("datasets") || !spec["datasets"].is_array())
    throw std::invalid_argument("spec: needs an object with a 'datasets' array");
  seed = static_cast<std::uint64_t>(numberOr(spec, "seed", 1, "spec"));
  std::vector<DatasetEntry> out;
  for (std::size_t i = 0; i < spec["datasets"].size(); ++i) {
    const json& d = spec["datasets"][i];
    const std::string where = "spec: datasets[" + std::to_string(i) + "]";
    if (!d.contains("name") || !d["name"].is_string()) throw std::invalid_argument(where + ": needs a 'name'");
    DatasetEntry e;
    e.name = d["name"];
    // The name is a folder under -o: it must not climb out of it or hide in it.
    if (e.name.empty() || e.name.size() > 100 || e.name[0] == '.' ||
        e.name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-.") != std::string::npos)
      throw std::invalid_argument(where + ": name '" + e.name +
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
    if (e.sun_probability < 0 || e.sun_probability > 1 || e.sun_min < 0 || e.sun_max > 1 || e.sun_max < e.sun_min)
      throw std::invalid_argument(w + ": sunlight probability/min/max must be in [0, 1] with min <= max");
    if (!d.contains("scenes") || !d["scenes"].is_array()) throw std::invalid_argument(w + ": needs a 'scenes' array");
    for (std::size_t k = 0; k < d["scenes"].size(); ++k) {
      const json& s = d["scenes"][k];
      const std::string ws = w + " scenes[" + std::to_string(k) + "]";
      if (!s.contains("scene") || !s["scene"].is_string()) throw std::invalid_argument(ws + ": needs a 'scene' name");
      SceneEntry se;
      se.scene = s["scene"];
      se.tag = s.value("tag", se.scene);
      const double c = numberOr(s, "count", 1, ws);
      if (!(c >= 0) || c * scale > 1e6) throw std::invalid_argument(ws + ": count must be in [0, 1e6] (after --scale)");
      se.count = static_cast<std::size_t>(std::max(1.0, std::round(c * scale)));
      se.params = s.value("params", json::object());
      if (!se.params.is_object()) throw std::invalid_argument(ws + ": 'params' must be an object");
      // Build once with the range midpoints so unknown scenes/parameters fail before any output.
      sim::Rng probe(0, 0);
      std::map<std::string, std::string> p;
      for (auto it = se.params.begin(); it != se.params.end(); ++it) p[it.key()] = drawParam(ws + " '" + it.key() + "'", it.value(), probe);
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

// The manifest line of a snapshot: what pcl_terrain_eval reads as its truth.
json manifestLine(const std::string& name, const json& meta) {
  return {{"file", name}, {"dataset", meta["dataset"]}, {"scene", meta["scene"]}, {"tag", meta["tag"]},
          {"class", meta["class"]}, {"passable", meta["passable"]}, {"valid", meta["valid"]},
          {"sensor", meta["sensor"]}, {"frame", meta["frame"]}, {"sensor_height_m", meta["mount"]["height_m"]},
          {"sensor_forward_m", meta["mount"]["forward_m"]}, {"pitch_deg", meta["mount"]["pitch_deg"]},
          {"roll_deg", meta["mount"]["roll_deg"]}, {"yaw_deg", meta["mount"]["yaw_deg"]},
          {"points", meta["points"]}, {"seed", meta["seed"]}, {"sunlight", meta["sunlight"]}};
}

}  // namespace

std::size_t runDataset(const DatasetOptions& options, const ToolShell& shell) {
  std::string text, error;
  if (!io::readTextFile(options.spec_path, text, error))
    throw std::invalid_argument("cannot read dataset spec '" + options.spec_path + "': " + error);
  json spec;
  try {
    spec = io::parseJson(text);
  } catch (const std::exception& ex) {
    throw std::invalid_argument("dataset spec '" + options.spec_path + "' is not valid JSON: " + ex.what());
  }
  std::uint64_t seed = 1;
  const auto datasets = parseSpec(spec, options.scale, seed);
  std::filesystem::create_directories(options.out_dir);
  const std::filesystem::path root(options.out_dir);
  std::string manifest;
  std::size_t total = 0, written = 0;
  for (const auto& d : datasets)
    for (const auto& s : d.scenes) total += s.count;
  const auto progress = shell.progress(total);
  const auto t0 = std::chrono::steady_clock::now();
  for (std::size_t di = 0; di < datasets.size(); ++di) {
    const auto& d = datasets[di];
    sim::SensorModel sensor = sim::makeSensor(d.sensor);
    std::size_t index = 0;
    for (const auto& s : d.scenes) {
      for (std::size_t n = 0; n < s.count; ++n, ++index) {
        const std::uint64_t snap_seed = sim::mix64(seed * 1000003u + di * 7919u + index);
        sim::Rng rng(snap_seed, 0xDA7Au);
        SnapshotInfo info;
        info.scene = s.scene;
        info.sensor = d.sensor;
        info.seed = snap_seed;
        info.mount = d.mount;
        info.robot_frame = options.robot_frame;
        for (auto it = s.params.begin(); it != s.params.end(); ++it) info.params[it.key()] = drawParam(it.key(), it.value(), rng);
        info.sunlight = rng.uniform() < d.sun_probability ? rng.uniform(d.sun_min, d.sun_max) : 0.0;
        sensor.sunlight = info.sunlight;
        const sim::Scene scene = sim::makeScene(s.scene, info.params, snap_seed);
        const sim::Simulator simulator(sensor);
        sim::Snapshot snap;
        // A robot driving around sometimes looks at nothing; redraw such poses a few times.
        for (int attempt = 0; attempt < 5; ++attempt) {
          info.pose = sim::samplePose(scene.pose_range, snap_seed, static_cast<std::uint64_t>(attempt));
          snap = simulator.render(scene, info.mount, info.pose, snap_seed);
          if (snap.label.valid) break;
        }
        char name[256];
        std::snprintf(name, sizeof name, "%s/%s_%05zu_%s.pcd", d.name.c_str(), d.name.c_str(), index, s.scene.c_str());
        json meta = describe(info, scene, snap);
        meta["dataset"] = d.name;
        meta["tag"] = s.tag;
        writeSnapshot((root / name).string(), meta, snap, options.robot_frame);
        const json line = manifestLine(name, meta);
        manifest += io::toJsonLine(line) + "\n";
        if (shell.json()) {
          json record = shell.record();
          record.update(line);
          record["file"] = (root / name).string();
          record["status"] = "ok";
          progress->clear();
          shell.emit(record);
        }
        progress->update(++written);
      }
    }
  }
  progress->clear();
  const std::string manifest_path = (root / "manifest.jsonl").string();
  if (!io::writeTextAtomically(manifest_path, manifest, error))
    throw std::runtime_error("cannot write '" + manifest_path + "': " + error);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!shell.quiet() && !shell.json())
    std::printf("[done, %.1f s : %zu snapshots in %zu datasets] manifest: %s\n", s, written, datasets.size(),
                manifest_path.c_str());
  return written;
}

}  // namespace pcl_terrain::apps
