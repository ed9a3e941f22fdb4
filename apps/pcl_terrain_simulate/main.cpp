// pcl_terrain_simulate: labelled range snapshots from the sim module (one scene, or a whole
// dataset). Exit 0 written, 1 a snapshot could not be written, 2 usage error (options, scene,
// sensor or spec).
#include "dataset_runner.h"
#include "dem_runner.h"
#include "snapshot_writer.h"

#include <pcl_terrain/options/mount_options.h>
#include <pcl_terrain/apps/tool_shell.h>
#include <pcl_terrain/common/angles.h>
#include <pcl_terrain/common/atomic_write.h>
#include <pcl_terrain/sim/dem_io.h>
#include <pcl_terrain/sim/scene_library.h>

#include <CLI/CLI.hpp>

#include <cstdio>
#include <iostream>
#include <map>
#include <stdexcept>
#include <vector>

using namespace pcl_terrain;
using namespace pcl_terrain::apps;

namespace {
constexpr const char* kTool = "pcl_terrain_simulate";
// The opening of --help: what the tool does and in which frames.
constexpr const char* kDescription = R"(
Simulate labelled range snapshots (PCD XYZL + JSON sidecar) of terrain scenes: one scene (--scene)
or a whole dataset (--dataset spec.json, with manifest.jsonl), or a rover at random poses over a DEM
(--dem FILE --snapshots N, truth from the surface: docs/DEM.md). Points are written in the robot frame
(levelled, the robot's floor at z = 0) or, with --frame sensor, as the sensor sees them.)";
// What one --json record holds.
constexpr const char* kJsonHelp =
    "one simulate/1 record per snapshot written (file, scene, sensor, class, passable, points)";

void listScenes() {
  for (const auto& k : sim::sceneKinds()) {
    std::printf("%-16s %s\n", k.name.c_str(), k.description.c_str());
    for (const auto& p : k.params) {
      if (p.default_list.empty())
        std::printf("    %-16s default %-8g [%g, %g]  %s\n", p.name.c_str(), p.default_value,
                    p.min_value, p.max_value, p.description.c_str());
      else
        std::printf("    %-16s default %-8s [%g, %g]  %s\n", p.name.c_str(), p.default_list.c_str(),
                    p.min_value, p.max_value, p.description.c_str());
    }
  }
}

int runSimulate(int argc, char** argv) {
  ToolShell shell(kTool, kDescription, "simulate/1", kJsonHelp);
  CLI::App& app = shell.app();
  std::string scene_name, sensor_name = "sr3000", output, dataset, frame = "robot";
  std::vector<std::string> params;
  std::uint64_t seed = 1;
  double sunlight = 0.0, scale = 1.0;
  double x = 0, y = 0, yaw_deg = 0;
  bool list_scenes = false, list_sensors = false;
  options::MountOptions mount;
  app.add_option("--scene", scene_name, "scene kind (see --list-scenes)");
  app.add_option("--param", params,
                 "scene parameter name=value (repeatable; lists comma-separated)");
  app.add_option(
         "--sensor", sensor_name,
         "sensor: sr3000, stereo_stoc, lidar64, usarsim_tof (--dem: usarsim_tof unless given)")
      ->capture_default_str();
  app.add_option("--seed", seed, "random seed (noise, random scene parts)")->capture_default_str();
  app.add_option("-o,--output", output,
                 "output .pcd (single scene; its folder must exist) or directory (--dataset, "
                 "--dem; made if missing)");
  app.add_option("--dataset", dataset, "dataset spec JSON: many snapshots + manifest.jsonl");
  app.add_option("--scale", scale, "--dataset: multiply every snapshot count")
      ->capture_default_str();
  app.add_option("--frame", frame,
                 "frame of the written points: robot (levelled, floor at z = 0) or sensor")
      ->check(CLI::IsMember({"robot", "sensor"}))
      ->capture_default_str();
  options::addMountOptions(app, mount);
  app.add_option("--x", x, "robot x in the scene [m]")->capture_default_str();
  app.add_option("--y", y, "robot y in the scene [m]")->capture_default_str();
  app.add_option("--yaw", yaw_deg, "robot heading in the scene [deg]")->capture_default_str();
  app.add_option("--sunlight", sunlight, "ToF bright-sunlight corruption [0-1]")
      ->capture_default_str();
  DemOptions dem;
  double max_incline_deg = rad2deg(dem.robot.limits.max_incline);
  app.add_option(
      "--dem", dem.dem_path,
      std::string("DEM scene: a .npy height grid (with --dem-resolution) or a GeoTIFF (.tif, ") +
          (sim::demGeoTiffSupported() ? "read through GDAL" : "this build has no GDAL") +
          "); writes --snapshots snapshots and manifest.jsonl under -o DIR; default "
          "sensor usarsim_tof, mount 0.45 m up and 2 deg down (seed 001) unless a --sensor-* "
          "option is given");
  app.add_option("--dem-resolution", dem.npy_resolution, "--dem .npy: node spacing [m]");
  app.add_option("--snapshots", dem.snapshots, "--dem: number of snapshots")->capture_default_str();
  app.add_option("--max-step", dem.robot.limits.max_step, "--dem truth: largest passable step [m]")
      ->capture_default_str();
  app.add_option("--max-incline", max_incline_deg, "--dem truth: largest passable incline [deg]")
      ->capture_default_str();
  app.add_option("--footprint-length", dem.robot.footprint_length,
                 "--dem: robot length, centred on its reference point [m]")
      ->capture_default_str();
  app.add_option("--footprint-width", dem.robot.footprint_width,
                 "--dem: robot width = width of the truth corridor [m]")
      ->capture_default_str();
  app.add_option("--ahead-near", dem.robot.ahead_near, "--dem truth: corridor start ahead [m]")
      ->capture_default_str();
  app.add_option("--ahead-far", dem.robot.ahead_far, "--dem truth: corridor end ahead [m]")
      ->capture_default_str();
  std::vector<double> pose_x_range;
  app.add_option(
         "--pose-x-range", pose_x_range,
         "--dem: draw poses only with world x in MIN,MAX [m] (a spatial split: choose on one "
         "part of the DEM, check on another); default the whole DEM")
      ->delimiter(',')
      ->expected(2)
      ->allow_extra_args(false);
  app.add_flag("--list-scenes", list_scenes, "print the scene kinds and their parameters");
  app.add_flag("--list-sensors", list_sensors, "print the sensor names");
  if (const std::optional<int> exit_code = shell.parse(argc, argv)) return *exit_code;
  if (list_scenes) {
    listScenes();
    return 0;
  }
  if (list_sensors) {
    for (const auto& n : sim::sensorNames()) std::printf("%s\n", n.c_str());
    return 0;
  }
  try {
    if (!dem.dem_path.empty()) {
      if (output.empty()) return shell.usageError("--dem needs -o <directory>");
      if (!dataset.empty() || !scene_name.empty())
        return shell.usageError("--dem goes without --scene and --dataset");
      if (!pose_x_range.empty()) {
        if (pose_x_range.size() != 2 || !(pose_x_range[0] < pose_x_range[1]))
          return shell.usageError("--pose-x-range needs MIN,MAX [m] with MIN < MAX");
        dem.pose_x_min = pose_x_range[0];
        dem.pose_x_max = pose_x_range[1];
      }
      dem.seed = seed;
      dem.out_dir = output;
      dem.robot_frame = frame == "robot";
      dem.robot.limits.max_incline = deg2rad(max_incline_deg);
      dem.sunlight = sunlight;
      if (app.count("--sensor")) dem.sensor = sensor_name;
      sim::makeSensor(dem.sensor);  // an unknown sensor is a usage error
      // The seed's mount unless the command line sets one.
      for (const char* opt : {"--sensor-height", "--sensor-forward", "--sensor-pitch",
                              "--sensor-roll", "--sensor-yaw"})
        if (app.count(opt)) dem.mount = mount.toMount();
      std::string error;
      if (!runDemDataset(dem, shell, error)) {
        const std::string prefix = dem.dem_path + ": ";  // reportFailure names the file itself
        if (error.compare(0, prefix.size(), prefix) == 0) error.erase(0, prefix.size());
        shell.reportFailure(dem.dem_path, error);
        return shell.exitCode();
      }
      return 0;
    }
    if (!dataset.empty()) {
      if (output.empty()) return shell.usageError("--dataset needs -o <directory>");
      if (!(scale > 0)) return shell.usageError("--scale must be > 0");
      // The spec is this run's input: a bad one is a failed input (exit 1, the failure record
      // naming the file), as every tool reports a bad input file, not a usage error.
      try {
        runDataset({dataset, output, scale, frame == "robot"}, shell);
      } catch (const std::invalid_argument& e) {
        shell.reportFailure(dataset, e.what());
        return shell.exitCode();
      }
      return 0;
    }
    if (scene_name.empty())
      return shell.usageError("give --scene NAME (or --dataset, --list-scenes)");
    if (output.empty()) return shell.usageError("give -o out.pcd");
    // Before rendering, as every tool checks a file output: its folder must exist (issue 30). The
    // one failure shape, as texton's outputs: "FILE: cannot write (reason)", exit 1.
    if (std::string error; !io::checkOutputFile(output, error)) {
      shell.reportFailure(output, "cannot write (" + error + ")");
      return shell.exitCode();
    }
    std::map<std::string, std::string> param_map;
    for (const auto& p : params) {
      const auto eq = p.find('=');
      if (eq == std::string::npos || eq == 0)
        return shell.usageError("--param '" + p + "' is not name=value");
      param_map[p.substr(0, eq)] = p.substr(eq + 1);
    }
    sim::SensorModel sensor = sim::makeSensor(sensor_name);
    sensor.sunlight = sunlight;
    const sim::Scene scene = sim::makeScene(scene_name, param_map, seed);
    const sim::Simulator simulator(sensor);
    SnapshotInfo info;
    info.scene = scene_name;
    info.sensor = sensor_name;
    info.seed = seed;
    info.params = param_map;
    info.mount = mount.toMount();
    info.pose = {static_cast<float>(x), static_cast<float>(y), 0.f,
                 static_cast<float>(deg2rad(yaw_deg))};
    info.robot_frame = frame == "robot";
    info.sunlight = sunlight;
    const sim::Snapshot snap = simulator.render(scene, info.mount, info.pose, seed);
    const auto meta = describe(info, scene, snap);
    try {
      writeSnapshot(output, meta, snap, info.robot_frame);
    } catch (const std::runtime_error& e) {
      shell.reportFailure(output, e.what());
      return shell.exitCode();
    }
    if (shell.json()) {
      nlohmann::json record = shell.record();
      record["file"] = output;
      record["status"] = "ok";
      for (const char* key : {"scene", "sensor", "class", "passable", "points", "valid", "seed"})
        record[key] = meta[key];
      record["time_ms"] = snap.time_ms;
      shell.emit(record);
    } else if (!shell.quiet()) {
      std::printf("%s: %s %s class=%s passable=%s points=%zu [done, %.1f ms : %zu pixels]\n",
                  output.c_str(), scene_name.c_str(), sensor_name.c_str(),
                  meta["class"].get<std::string>().c_str(),
                  meta["passable"].get<bool>() ? "yes" : "no", meta["points"].get<std::size_t>(),
                  snap.time_ms, sensor.size());
    }
    return 0;
  } catch (const std::invalid_argument& e) {
    return shell.usageError(e.what());
  } catch (const std::runtime_error& e) {
    shell.note(e.what());
    return 1;
  }
}
}  // namespace

int main(int argc, char** argv) {
  return runGuarded(kTool, [&] { return runSimulate(argc, argv); });
}
