#include "classify_job.h"

#include <pcl_terrain/common/cloud_io.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <filesystem>

namespace pcl_terrain::apps {

namespace {
constexpr double kAbsurdCoordinate = 1e5;  // [m]: beyond any range sensor, a corrupt file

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
    if (!io::loadCloud(path, *cloud, error)) return fail(outcome, error);
    if (io::hasAbsurdCoordinates(*cloud, kAbsurdCoordinate, error))
      return fail(outcome, "absurd coordinates: " + error);
    if (cloud->empty()) return fail(outcome, "empty cloud (0 points)");
    if (std::none_of(cloud->begin(), cloud->end(), [](const pcl::PointXYZ& p) {
          return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
        }))
      return fail(outcome, "no finite point (all " + std::to_string(cloud->size()) + " are NaN/inf)");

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
    if (!job.split_dir.empty() && outcome.result.status != Status::Error) {
      // As pcl_sac_segmentation_plane: the drivable plane's points and the rest, in input order.
      pcl::PointCloud<pcl::PointXYZ> ground, rest;
      std::vector<bool> on(cloud->size(), false);
      for (const auto i : r.drivable) on[static_cast<std::size_t>(i)] = true;
      for (std::size_t i = 0; i < cloud->size(); ++i) {
        const pcl::PointXYZ& p = (*cloud)[i];
        if (on[i]) ground.push_back(p);
        else if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) rest.push_back(p);
      }
      const auto base = std::filesystem::path(job.split_dir) / output_stem;
      outcome.ground_file = base.string() + ".ground.pcd";
      outcome.nonground_file = base.string() + ".nonground.pcd";
      if (!io::savePcdAtomically(outcome.ground_file, ground, error) ||
          !io::savePcdAtomically(outcome.nonground_file, rest, error)) {
        outcome.ground_file.clear();
        outcome.nonground_file.clear();
        return fail(outcome, "cannot write --split clouds: " + error);
      }
    }
  } catch (const std::exception& e) {
    return fail(outcome, std::string("internal error: ") + e.what());
  }
  return outcome;
}

}  // namespace pcl_terrain::apps
