// pcl_terrain_simulate: labelled range snapshots from the sim module (one scene, or a whole dataset).
#include "dataset_runner.h"
#include "snapshot_writer.h"

#include <pcl_terrain/sim/scene_library.h>

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <stdexcept>

namespace {

void listScenes() {
  for (const auto& k : pcl_terrain::sim::sceneKinds()) {
    std::printf("%-16s %s\n", k.name.c_str(), k.description.c_str());
    for (const auto& p : k.params) {
      if (p.default_list.empty())
        std::printf("    %-16s default %-8g [%g, %g]  %s\n", p.name.c_str(), p.default_value, p.min_value, p.max_value,
                    p.description.c_str());
      else
        std::printf("    %-16s default %-8s [%g, %g]  %s\n", p.name.c_str(), p.default_list.c_str(), p.min_value,
                    p.max_value, p.description.c_str());
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  namespace sim = pcl_terrain::sim;
  CLI::App app{"Simulate labelled range snapshots (PCD XYZL + JSON sidecar) of terrain scenes"};
  std::string scene_name, sensor_name = "sr3000", output, dataset, frame = "robot";
  std::vector<std::string> params;
  std::uint64_t seed = 1;
  double height = 0.45, pitch_deg = 15.0, roll_deg = 0.0, sunlight = 0.0, scale = 1.0;
  double x = 0, y = 0, yaw_deg = 0;
  bool list_scenes = false, list_sensors = false, quiet = false;
  app.add_option("--scene", scene_name, "scene kind (see --list-scenes)");
  app.add_option("--param", params, "scene parameter name=value (repeatable; lists comma-separated)");
  app.add_option("--sensor", sensor_name, "sensor: sr3000, stereo_stoc, lidar64, usarsim_tof")->capture_default_str();
  app.add_option("--seed", seed, "random seed (noise, random scene parts)")->capture_default_str();
  app.add_option("-o,--output", output, "output .pcd (single scene) or directory (--dataset)");
  app.add_option("--dataset", dataset, "dataset spec JSON: many snapshots + manifest.jsonl");
  app.add_option("--scale", scale, "--dataset: multiply every snapshot count")->capture_default_str();
  app.add_option("--frame", frame, "frame of the written points: robot (levelled, origin at sensor) or sensor")
      ->check(CLI::IsMember({"robot", "sensor"}))->capture_default_str();
  app.add_option("--sensor-height", height, "sensor height above the robot's ground [m]")->capture_default_str();
  app.add_option("--sensor-pitch", pitch_deg, "sensor pitch, positive looks down [deg]")->capture_default_str();
  app.add_option("--sensor-roll", roll_deg, "sensor roll [deg]")->capture_default_str();
  app.add_option("--x", x, "robot x in the scene [m]")->capture_default_str();
  app.add_option("--y", y, "robot y in the scene [m]")->capture_default_str();
  app.add_option("--yaw", yaw_deg, "robot heading [deg]")->capture_default_str();
  app.add_option("--sunlight", sunlight, "ToF bright-sunlight corruption [0-1]")->capture_default_str();
  app.add_flag("--list-scenes", list_scenes, "print the scene kinds and their parameters");
  app.add_flag("--list-sensors", list_sensors, "print the sensor names");
  app.add_flag("-q,--quiet", quiet, "no summary line");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  if (list_scenes) { listScenes(); return 0; }
  if (list_sensors) { for (const auto& n : sim::sensorNames()) std::printf("%s\n", n.c_str()); return 0; }
  try {
    if (!dataset.empty()) {
      if (output.empty()) throw std::invalid_argument("--dataset needs -o <directory>");
      if (!(scale > 0)) throw std::invalid_argument("--scale must be > 0");
      pcl_terrain::simulate::runDataset({dataset, output, scale, frame == "robot", quiet});
      return 0;
    }
    if (scene_name.empty()) throw std::invalid_argument("give --scene NAME (or --dataset, --list-scenes)");
    if (output.empty()) throw std::invalid_argument("give -o out.pcd");
    std::map<std::string, std::string> param_map;
    for (const auto& p : params) {
      const auto eq = p.find('=');
      if (eq == std::string::npos || eq == 0) throw std::invalid_argument("--param '" + p + "' is not name=value");
      param_map[p.substr(0, eq)] = p.substr(eq + 1);
    }
    sim::SensorModel sensor = sim::makeSensor(sensor_name);
    sensor.sunlight = sunlight;
    const sim::Scene scene = sim::makeScene(scene_name, param_map, seed);
    const sim::Simulator simulator(sensor);
    pcl_terrain::simulate::SnapshotInfo info;
    info.scene = scene_name;
    info.sensor = sensor_name;
    info.seed = seed;
    info.params = param_map;
    info.mount.height = height;
    info.mount.pitch = pitch_deg * M_PI / 180.0;
    info.mount.roll = roll_deg * M_PI / 180.0;
    info.pose = {static_cast<float>(x), static_cast<float>(y), 0.f, static_cast<float>(yaw_deg * M_PI / 180.0)};
    info.robot_frame = frame == "robot";
    info.sunlight = sunlight;
    const sim::Snapshot snap = simulator.render(scene, info.mount, info.pose, seed);
    const auto meta = pcl_terrain::simulate::describe(info, scene, snap);
    pcl_terrain::simulate::writeSnapshot(output, meta, snap, info.robot_frame);
    if (!quiet)
      std::printf("%s: %s %s class=%s passable=%s points=%zu [done, %.1f ms : %zu pixels]\n", output.c_str(),
                  scene_name.c_str(), sensor_name.c_str(), meta["class"].get<std::string>().c_str(),
                  meta["passable"].get<bool>() ? "yes" : "no", meta["points"].get<std::size_t>(), snap.time_ms,
                  sensor.size());
    return 0;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "pcl_terrain_simulate: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pcl_terrain_simulate: error: %s\n", e.what());
    return 1;
  }
}
