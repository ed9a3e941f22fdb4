#include "dem_runner.h"

#include "dataset_writer.h"
#include "snapshot_writer.h"

#include <pcl_terrain/sim/dem_io.h>
#include <pcl_terrain/sim/height_field.h>
#include <pcl_terrain/sim/random.h>
#include <pcl_terrain/sim/simulator.h>

#include <chrono>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>

namespace pcl_terrain::apps {
namespace {

using nlohmann::json;

// Draws per snapshot before giving up: a DEM mostly nodata or steep leaves few valid poses.
constexpr int kMaxDraws = 2000;

struct DemPose {
  sim::DemPlacement place;
  sim::DemTruth truth;
  SensorMount mount;  // the seed's mount on the tilted body
  sim::Snapshot snap;
};

// Draws poses for snapshot n until the footprint, the corridor and the view are all valid.
DemPose drawPose(const sim::HeightField& f, const sim::Scene& scene, const sim::Simulator& sim,
                 const DemOptions& o, std::uint64_t snap_seed, std::size_t n) {
  const double reach = std::max(o.robot.ahead_far, 0.5 * std::hypot(o.robot.footprint_length,
                                                                    o.robot.footprint_width)) +
                       f.resolution;
  const double x0 = f.origin.x() + reach, x1 = f.origin.x() + (f.nx - 1) * f.resolution - reach;
  const double y0 = f.origin.y() + reach, y1 = f.origin.y() + (f.ny - 1) * f.resolution - reach;
  if (!(x1 > x0) || !(y1 > y0))
    throw std::runtime_error("the DEM is smaller than the robot's reach (" + std::to_string(reach) +
                             " m from the border)");
  // --pose-x-range: the part of the DEM the poses are drawn from (whole DEM: the same draws).
  const double px0 = std::max(x0, o.pose_x_min), px1 = std::min(x1, o.pose_x_max);
  if (!(px1 > px0))
    throw std::runtime_error("--pose-x-range leaves no room for a pose (the DEM's poses lie in x " +
                             std::to_string(x0) + " .. " + std::to_string(x1) + " m)");
  sim::Rng rng(o.seed, 0xDE3u, n);
  std::string last;
  for (int draw = 0; draw < kMaxDraws; ++draw) {
    DemPose p;
    const double x = rng.uniform(px0, px1), y = rng.uniform(y0, y1), yaw = rng.uniform(-M_PI, M_PI);
    p.place = sim::placeRobot(f, x, y, yaw, o.robot);
    if (!p.place.valid) {
      last = p.place.reason;
      continue;
    }
    p.truth = sim::demTruth(f, p.place.pose, o.robot);
    if (!p.truth.valid) {
      last = p.truth.reason;
      continue;
    }
    p.mount = o.mount.tilted(p.place.pitch, p.place.roll);
    p.snap = sim.render(scene, p.mount, p.place.pose, snap_seed);
    std::size_t finite = 0;
    for (const auto& q : p.snap.robot_cloud.points) finite += std::isfinite(q.x) ? 1 : 0;
    if (finite < sim::SceneLabelRules().min_points) {
      last = "the sensor sees fewer than 50 points";
      continue;
    }
    return p;
  }
  throw std::runtime_error("snapshot " + std::to_string(n) + ": no valid pose in " +
                           std::to_string(kMaxDraws) + " draws (last: " + last + ")");
}

json truthJson(const sim::DemTruth& t, const sim::DemPlacement& p) {
  return {{"kind", toString(t.kind)},           {"incline_deg", rad2deg(t.incline)},
          {"max_jump_m", t.max_jump},           {"max_residual_m", t.max_residual},
          {"steep_share", t.steep_share},       {"split_residual_m", t.split_residual},
          {"split_at_m", t.split_at},           {"nodes", t.nodes},
          {"body_pitch_deg", rad2deg(p.pitch)}, {"body_roll_deg", rad2deg(p.roll)}};
}

}  // namespace

bool runDemDataset(const DemOptions& o, const ToolShell& shell, std::string& error) {
  o.robot.validate();
  o.mount.validate();
  if (o.snapshots == 0 || o.snapshots > 1000000)
    throw std::invalid_argument("--snapshots must be in [1, 1e6]");
  auto field = std::make_shared<sim::HeightField>();
  if (!sim::loadDem(o.dem_path, o.npy_resolution, *field, error)) return false;
  sim::Scene scene;
  scene.name = "dem";
  scene.params = {{"resolution_m", field->resolution},
                  {"nx", static_cast<double>(field->nx)},
                  {"ny", static_cast<double>(field->ny)},
                  {"origin_x_m", field->origin.x()},
                  {"origin_y_m", field->origin.y()}};
  scene.add(sim::makeHeightField(field));
  sim::SensorModel sensor = sim::makeSensor(o.sensor);
  sensor.sunlight = o.sunlight;
  sim::Simulator simulator(sensor);
  simulator.setLimits(o.robot.limits);
  DatasetWriter out(o.out_dir, o.robot_frame, shell, o.snapshots);
  const auto t0 = std::chrono::steady_clock::now();
  for (std::size_t n = 0; n < o.snapshots; ++n) {
    const std::uint64_t snap_seed = sim::mix64(o.seed * 1000003u + n);
    const DemPose p = drawPose(*field, scene, simulator, o, snap_seed, n);
    SnapshotInfo info;
    info.scene = "dem";
    info.sensor = o.sensor;
    info.seed = snap_seed;
    info.mount = p.mount;
    info.pose = p.place.pose;
    info.robot_frame = o.robot_frame;
    info.sunlight = o.sunlight;
    json meta = describe(info, scene, p.snap);
    // The truth is the DEM's (docs/DEM.md), not the visible-geometry label of the other scenes.
    meta["dataset"] = "dem";
    meta["tag"] = toString(p.truth.kind);
    meta["valid"] = true;
    meta["class"] = toString(p.truth.terrain_class);
    meta["passable"] = p.truth.passable;
    meta["dem"] = {{"file", o.dem_path}, {"resolution_m", field->resolution}};
    meta["dem_truth"] = truthJson(p.truth, p.place);
    char name[96];
    std::snprintf(name, sizeof name, "dem/dem_%05zu_%s.pcd", n, toString(p.truth.kind));
    out.add(name, meta, p.snap);
  }
  const std::string manifest_path = out.finish();
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!shell.quiet() && !shell.json())
    std::printf("[done, %.1f s : %zu snapshots over %s] manifest: %s\n", s, o.snapshots,
                o.dem_path.c_str(), manifest_path.c_str());
  return true;
}

}  // namespace pcl_terrain::apps
