#include "dataset_runner.h"

#include "dataset_spec.h"
#include "dataset_writer.h"
#include "snapshot_writer.h"

#include <pcl_terrain/common/angles.h>
#include <pcl_terrain/common/json_input.h>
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
using nlohmann::json;

std::size_t runDataset(const DatasetOptions& options, const ToolShell& shell) {
  std::string text, error;
  if (!io::readTextFile(options.spec_path, text, error))
    throw std::invalid_argument("cannot read the dataset spec: " + error);
  json spec;
  try {
    spec = io::parseJson(text);
  } catch (const std::exception& ex) {
    throw std::invalid_argument(std::string("the dataset spec is not valid JSON: ") + ex.what());
  }
  std::uint64_t seed = 1;
  const auto datasets = parseDatasetSpec(spec, options.scale, seed);
  std::size_t total = 0;
  for (const auto& d : datasets)
    for (const auto& s : d.scenes) total += s.count;
  DatasetWriter out(options.out_dir, options.robot_frame, shell, total);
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
        for (auto it = s.params.begin(); it != s.params.end(); ++it)
          info.params[it.key()] = drawParam(it.key(), it.value(), rng);
        info.sunlight = rng.uniform() < d.sun_probability ? rng.uniform(d.sun_min, d.sun_max) : 0.0;
        sensor.sunlight = info.sunlight;
        const sim::Scene scene = sim::makeScene(s.scene, info.params, snap_seed);
        const sim::Simulator simulator(sensor);
        sim::Snapshot snap;
        // A robot driving around sometimes looks at nothing; redraw such poses a few times.
        for (int attempt = 0; attempt < 5; ++attempt) {
          info.pose =
              sim::samplePose(scene.pose_range, snap_seed, static_cast<std::uint64_t>(attempt));
          snap = simulator.render(scene, info.mount, info.pose, snap_seed);
          if (snap.label.valid) break;
        }
        char name[256];
        std::snprintf(name, sizeof name, "%s/%s_%05zu_%s.pcd", d.name.c_str(), d.name.c_str(),
                      index, s.scene.c_str());
        json meta = describe(info, scene, snap);
        meta["dataset"] = d.name;
        meta["tag"] = s.tag;
        out.add(name, meta, snap);
      }
    }
  }
  const std::string manifest_path = out.finish();
  const std::size_t written = out.written();
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!shell.quiet() && !shell.json())
    std::printf("[done, %.1f s : %zu snapshots in %zu datasets] manifest: %s\n", s, written,
                datasets.size(), manifest_path.c_str());
  return written;
}

}  // namespace pcl_terrain::apps
