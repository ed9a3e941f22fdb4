#pragma once
// The output of a dataset run (--dataset or --dem): snapshots under one folder, their --json
// records and progress, and the manifest written at the end.
#include "snapshot_writer.h"

#include <pcl_terrain/apps/tool_shell.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <memory>
#include <string>

namespace pcl_terrain::apps {

/// Collects the snapshots of one run and writes root/manifest.jsonl once, atomically, at the end.
class DatasetWriter {
 public:
  /// A run of `total` snapshots under root (created), written in the robot or the sensor frame.
  DatasetWriter(std::filesystem::path root, bool robot_frame, const ToolShell& shell,
                std::size_t total);
  /// Writes the snapshot at root/name (PCD + sidecar), adds its manifest line, emits its --json
  /// record and moves the progress bar; throws std::runtime_error naming a file it cannot write.
  void add(const std::string& name, const nlohmann::json& meta, const sim::Snapshot& snap);
  /// Writes root/manifest.jsonl and returns its path; throws std::runtime_error if it cannot.
  std::string finish();
  /// Snapshots written so far.
  std::size_t written() const { return written_; }

 private:
  std::filesystem::path root_;
  bool robot_frame_ = true;
  const ToolShell& shell_;
  std::unique_ptr<ProgressBar> progress_;
  std::string manifest_;
  std::size_t written_ = 0;
};

}  // namespace pcl_terrain::apps
