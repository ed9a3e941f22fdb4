#include "snapshot_writer.h"

#include <pcl_terrain/common/angles.h>
#include <pcl_terrain/common/cloud_io.h>

#include <pcl_terrain/common/pcd_writer.h>
#include <pcl_terrain/sim/manifest_record.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace pcl_terrain::apps {

nlohmann::json describe(const SnapshotInfo& info, const sim::Scene& scene,
                        const sim::Snapshot& snap) {
  const auto& l = snap.label;
  nlohmann::json j;
  j["scene"] = info.scene;
  j["sensor"] = info.sensor;
  j["seed"] = info.seed;
  j["valid"] = l.valid;
  j["class"] = l.valid ? toString(l.terrain_class) : "none";
  j["passable"] = l.valid && l.passable;
  j["params"] = info.params;
  j["scene_params"] = scene.params;
  j["frame"] = info.robot_frame ? "robot" : "sensor";
  j["mount"] = {{"height_m", info.mount.height},
                {"forward_m", info.mount.forward},
                {"pitch_deg", rad2deg(info.mount.pitch)},
                {"roll_deg", rad2deg(info.mount.roll)},
                {"yaw_deg", rad2deg(info.mount.yaw)}};
  j["pose"] = {{"x_m", info.pose.x},
               {"y_m", info.pose.y},
               {"z_m", info.pose.z},
               {"yaw_deg", rad2deg(info.pose.yaw)}};
  j["sunlight"] = info.sunlight;
  j["label"] = {{"dominant_share", l.dominant_share},
                {"obstacle_share", l.obstacle_share},
                {"incline_deg", rad2deg(l.incline)},
                {"step_m", l.step},
                {"clean_points", l.points}};
  std::size_t finite = 0;
  for (const auto& p : snap.robot_cloud.points) finite += std::isfinite(p.x) ? 1 : 0;
  j["points"] = finite;
  j["width"] = snap.robot_cloud.width;
  j["height"] = snap.robot_cloud.height;
  j["sim_ms"] = snap.time_ms;
  if (!scene.stepfields.empty()) {
    // Ground truth for the stepfield model, in the robot base frame (z = 0 on the robot's ground).
    const sim::Stepfield f = sim::stepfieldInRobotFrame(scene.stepfields.front(), info.pose);
    j["stepfield"] = {{"origin_m", {f.origin.x(), f.origin.y()}},
                      {"grid_angle_deg", rad2deg(f.yaw)},
                      {"cell_m", f.cell},
                      {"nx", f.nx},
                      {"ny", f.ny},
                      {"base_z_m", f.base_z},
                      {"heights_m", f.heights}};
  }
  return j;
}

nlohmann::json manifestLine(const std::string& name, const nlohmann::json& meta) {
  // The side file's fields, as the one manifest record (sim/manifest_record.h) names them.
  sim::ManifestEntry e;
  e.file = name;
  e.dataset = meta.at("dataset").get<std::string>();
  e.scene = meta.at("scene").get<std::string>();
  e.tag = meta.at("tag").get<std::string>();
  e.sensor = meta.at("sensor").get<std::string>();
  e.valid = meta.at("valid").get<bool>();
  if (e.valid) e.terrain_class = fromStringOrThrow<TerrainClass>(meta.at("class"));
  e.passable = meta.at("passable").get<bool>();
  e.robot_frame = meta.at("frame") == "robot";
  const nlohmann::json& m = meta.at("mount");
  e.mount.height = m.at("height_m").get<double>();
  e.mount.forward = m.at("forward_m").get<double>();
  e.mount.pitch = deg2rad(m.at("pitch_deg").get<double>());
  e.mount.roll = deg2rad(m.at("roll_deg").get<double>());
  e.mount.yaw = deg2rad(m.at("yaw_deg").get<double>());
  e.points = meta.at("points").get<std::size_t>();
  e.seed = meta.at("seed").get<std::uint64_t>();
  e.sunlight = meta.at("sunlight").get<double>();
  return sim::toManifestLine(e);
}

void writeSnapshot(const std::string& pcd_path, const nlohmann::json& meta,
                   const sim::Snapshot& snap, bool robot_frame) {
  const std::filesystem::path path(pcd_path);
  // Its folder must exist (issue 26: no other tool creates a file output's folders); a dataset
  // makes its own sub-folders (dataset_writer.cpp).
  const auto& cloud = robot_frame ? snap.robot_cloud : snap.sensor_cloud;
  std::string error;
  // Compressed: stereo frames are mostly NaN where surfaces lack texture, which LZF shrinks well.
  if (!io::savePcdAtomically(pcd_path, cloud, io::PcdData::BinaryCompressed, error))
    throw std::runtime_error("cannot write '" + pcd_path + "': " + error);
  std::filesystem::path side = path;
  side.replace_extension(".json");
  if (!io::writeTextAtomically(
          side.string(), meta.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n",
          error))
    throw std::runtime_error("cannot write '" + side.string() + "': " + error);
}

}  // namespace pcl_terrain::apps
