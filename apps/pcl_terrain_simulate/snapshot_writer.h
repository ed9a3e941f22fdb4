#pragma once
// Writes one simulated snapshot: the PCD (XYZL) and its JSON sidecar.
#include <pcl_terrain/sim/simulator.h>

#include <nlohmann/json.hpp>

#include <map>
#include <string>

namespace pcl_terrain::apps {

/// What produced a snapshot (goes into the sidecar and the manifest).
struct SnapshotInfo {
  std::string scene;
  std::string sensor;
  std::uint64_t seed = 0;
  std::map<std::string, std::string> params;  // as given
  SensorMount mount;
  sim::RobotPose pose;
  bool robot_frame = true;
  double sunlight = 0.0;
};

/// Truth of the snapshot as JSON: scene, sensor, seed, class, passable, params, mount, pose, ...
nlohmann::json describe(const SnapshotInfo& info, const sim::Scene& scene,
                        const sim::Snapshot& snap);

/// The manifest line of a snapshot (file = its path under the manifest's folder): what
/// pcl_terrain_eval reads as its truth.
nlohmann::json manifestLine(const std::string& name, const nlohmann::json& meta);

/// Writes pcd_path (binary compressed XYZL) and the sidecar next to it (.json), each through a
/// temporary file and a rename (never half a file); throws std::runtime_error naming the file.
void writeSnapshot(const std::string& pcd_path, const nlohmann::json& meta,
                   const sim::Snapshot& snap, bool robot_frame);

}  // namespace pcl_terrain::apps
