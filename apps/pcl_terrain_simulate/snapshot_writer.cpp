#include "snapshot_writer.h"

#include <pcl/io/pcd_io.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace pcl_terrain::simulate {

nlohmann::json describe(const SnapshotInfo& info, const sim::Scene& scene, const sim::Snapshot& snap) {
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
  j["mount"] = {{"height_m", info.mount.height}, {"pitch_deg", info.mount.pitch * 180.0 / M_PI},
                {"roll_deg", info.mount.roll * 180.0 / M_PI}};
  j["pose"] = {{"x_m", info.pose.x}, {"y_m", info.pose.y}, {"z_m", info.pose.z}, {"yaw_deg", info.pose.yaw * 180.0 / M_PI}};
  j["sunlight"] = info.sunlight;
  j["label"] = {{"dominant_share", l.dominant_share}, {"obstacle_share", l.obstacle_share},
                {"incline_deg", l.incline * 180.0 / M_PI}, {"step_m", l.step}, {"clean_points", l.points}};
  std::size_t finite = 0;
  for (const auto& p : snap.robot_cloud.points) finite += std::isfinite(p.x) ? 1 : 0;
  j["points"] = finite;
  j["width"] = snap.robot_cloud.width;
  j["height"] = snap.robot_cloud.height;
  j["sim_ms"] = snap.time_ms;
  if (!scene.stepfields.empty()) {
    // Ground truth for the stepfield model, in the robot base frame (z = 0 on the robot's ground).
    const sim::Stepfield f = sim::stepfieldInRobotFrame(scene.stepfields.front(), info.pose);
    j["stepfield"] = {{"origin_m", {f.origin.x(), f.origin.y()}}, {"grid_angle_deg", f.yaw * 180.0 / M_PI},
                      {"cell_m", f.cell}, {"nx", f.nx}, {"ny", f.ny}, {"base_z_m", f.base_z}, {"heights_m", f.heights}};
  }
  return j;
}

void writeSnapshot(const std::string& pcd_path, const nlohmann::json& meta, const sim::Snapshot& snap, bool robot_frame) {
  const std::filesystem::path path(pcd_path);
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  const auto& cloud = robot_frame ? snap.robot_cloud : snap.sensor_cloud;
  // Compressed: stereo frames are mostly NaN where surfaces lack texture, which LZF shrinks well.
  if (pcl::io::savePCDFileBinaryCompressed(pcd_path, cloud) != 0)
    throw std::runtime_error("cannot write '" + pcd_path + "'");
  std::filesystem::path side = path;
  side.replace_extension(".json");
  std::ofstream out(side);
  if (!out) throw std::runtime_error("cannot write '" + side.string() + "'");
  out << meta.dump(2) << "\n";
}

}  // namespace pcl_terrain::simulate
