#include "classify_job.h"

#include <pcl_terrain/common/cloud_io.h>

#include <algorithm>
#include <exception>
#include <filesystem>

namespace pcl_terrain::apps {

namespace {
FileOutcome fail(FileOutcome o, const std::string& reason) {
  o.result.status = Status::Error;
  o.result.error = reason;
  return o;
}
}  // namespace

FileOutcome classifyFile(const std::string& path, const std::string& output_stem, const ClassifyJob& job) {
  FileOutcome outcome;
  outcome.file = path;
  try {
    auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    std::string error;
    // Georeferenced clouds are re-centred, corrupt ones refused (common/coordinate_range.h).
    Eigen::Vector3d offset;
    if (!io::loadCheckedCloud(path, *cloud, offset, error)) return fail(outcome, error);

    HoughTerrainPipeline<pcl::PointXYZ> pipeline(job.pipeline);
    const HoughTerrainResult r = pipeline.process(cloud);
    outcome.result = r.classification;
    outcome.drivable_points = r.drivable.size();
    if (!job.labels_dir.empty() && outcome.result.status != Status::Error) {
      outcome.labels_file = (std::filesystem::path(job.labels_dir) / (output_stem + ".labels.pcd")).string();
      if (!io::savePcdAtomically(outcome.labels_file, HoughTerrainPipeline<pcl::PointXYZ>::labelCloud(*cloud, r.drivable),
                                 error)) {
        outcome.labels_file.clear();
        return fail(outcome, "cannot write labels: " + error);
      }
    }
  } catch (const std::exception& e) {
    return fail(outcome, std::string("internal error: ") + e.what());
  }
  return outcome;
}

}  // namespace pcl_terrain::apps
