#pragma once
// --dataset spec.json: many snapshots with random robot poses, and a manifest (JSON lines).
#include <pcl_terrain/apps/tool_shell.h>

#include <nlohmann/json.hpp>

#include <string>

namespace pcl_terrain::apps {

/// Options of a dataset run.
struct DatasetOptions {
  std::string spec_path;
  std::string out_dir;
  double scale = 1.0;       // multiplies every snapshot count (quick runs)
  bool robot_frame = true;  // write points in the robot frame (else sensor frame)
};

/// Parses and validates the whole spec first (throws std::invalid_argument naming the item), then
/// writes every snapshot and out_dir/manifest.jsonl (atomically, at the end). With shell.json() one
/// simulate/1 record per snapshot on stdout; a progress bar and a summary line unless
/// shell.quiet(). Returns the number of snapshots written.
std::size_t runDataset(const DatasetOptions& options, const ToolShell& shell);

}  // namespace pcl_terrain::apps
