#include "dataset_writer.h"

#include <pcl_terrain/common/atomic_write.h>
#include <pcl_terrain/common/json_lines.h>

#include <stdexcept>

namespace pcl_terrain::apps {

DatasetWriter::DatasetWriter(std::filesystem::path root, bool robot_frame, const ToolShell& shell,
                             std::size_t total)
    : root_(std::move(root)),
      robot_frame_(robot_frame),
      shell_(shell),
      progress_(shell.progress(total)) {
  std::filesystem::create_directories(root_);
}

void DatasetWriter::add(const std::string& name, const nlohmann::json& meta,
                        const sim::Snapshot& snap) {
  const std::filesystem::path file = root_ / name;
  std::filesystem::create_directories(file.parent_path());  // the spec's names may have folders
  writeSnapshot(file.string(), meta, snap, robot_frame_);
  const nlohmann::json line = manifestLine(name, meta);
  manifest_ += io::toJsonLine(line) + "\n";
  if (shell_.json()) {
    nlohmann::json record = shell_.record();
    record.update(line);
    record["file"] = (root_ / name).string();
    record["status"] = "ok";
    progress_->clear();
    shell_.emit(record);
  }
  progress_->update(++written_);
}

std::string DatasetWriter::finish() {
  progress_->clear();
  const std::string path = (root_ / "manifest.jsonl").string();
  std::string error;
  if (!io::writeTextAtomically(path, manifest_, error))
    throw std::runtime_error("cannot write '" + path + "': " + error);
  return path;
}

}  // namespace pcl_terrain::apps
