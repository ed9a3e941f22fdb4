#pragma once
// --dataset spec.json: many snapshots with random robot poses, and a manifest (JSON lines).
#include <nlohmann/json.hpp>

#include <string>

namespace pcl_terrain::simulate {

/// Options of a dataset run.
struct DatasetOptions {
  std::string spec_path;
  std::string out_dir;
  double scale = 1.0;        // multiplies every snapshot count (quick runs)
  bool robot_frame = true;   // write points in the robot frame (else sensor frame)
  bool quiet = false;
};

/// Parses and validates the whole spec first (throws std::invalid_argument naming the item), then writes
/// every snapshot and out_dir/manifest.jsonl. Returns the number of snapshots written.
std::size_t runDataset(const DatasetOptions& options);

}  // namespace pcl_terrain::simulate
