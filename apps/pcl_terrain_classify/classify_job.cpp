#include "classify_job.h"

#include <pcl_terrain/apps/cloud_outputs.h>
#include <pcl_terrain/apps/file_job.h>
#include <pcl_terrain/common/cloud_io.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <filesystem>
#include <memory>

namespace pcl_terrain::apps {

namespace {
HoughTerrainPipeline<pcl::PointXYZ>& pipelineFor(const ClassifyJob& job) {
  return perThread(
      job, [&] { return std::make_unique<HoughTerrainPipeline<pcl::PointXYZ>>(job.pipeline); });
}
}  // namespace

FileOutcome classifyFile(const std::string& path, const std::string& output_stem,
                         const ClassifyJob& job) {
  FileOutcome outcome;
  outcome.file = path;
  try {
    auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    std::string error;
    // Georeferenced clouds are re-centred, corrupt ones refused (common/coordinate_range.h).
    Eigen::Vector3d offset;
    if (!io::loadCheckedCloud(path, *cloud, offset, error)) return failed(outcome, error);

    const HoughTerrainResult r = pipelineFor(job).process(cloud);
    outcome.result = r.classification;
    outcome.drivable_points = r.drivable.size();
    if (!job.labels_dir.empty() && outcome.result.status != Status::Error) {
      const std::string file =
          (std::filesystem::path(job.labels_dir) / (output_stem + ".labels.pcd")).string();
      if (!saveLabelCloud(file, *cloud, offset, r.drivable, error))
        return failed(outcome, "cannot write labels: " + error);
      outcome.outputs.push_back(file);
    }
    if (!job.split_dir.empty() && outcome.result.status != Status::Error) {
      // As pcl_sac_segmentation_plane: the drivable plane's points and the rest, in input order,
      // in the file's coordinates (the same writer as pcl_terrain_ground --split).
      const auto base = std::filesystem::path(job.split_dir) / output_stem;
      const std::string ground_file = base.string() + ".ground.pcd",
                        nonground_file = base.string() + ".nonground.pcd";
      if (!saveSplitClouds(ground_file, nonground_file, *cloud, offset, r.drivable, error))
        return failed(outcome, "cannot write --split clouds: " + error);
      outcome.outputs.push_back(ground_file);
      outcome.outputs.push_back(nonground_file);
    }
  } catch (const std::exception& e) {
    return failed(outcome, std::string("internal error: ") + e.what());
  }
  return outcome;
}

}  // namespace pcl_terrain::apps
