#include "classify_job.h"

#include <pcl_terrain/common/cloud_io.h>
#include <pcl_terrain/hough/hough_decision.h>
#include <pcl_terrain/hough/hough_plane_classifier.h>

#include <algorithm>
#include <filesystem>
#include <exception>

namespace pcl_terrain::apps {

namespace {
constexpr double kAbsurdCoordinate = 1e5;  // [m]: beyond any range sensor, a corrupt file

std::string labelsPathFor(const std::string& input, const std::string& dir) {
  std::string name = std::filesystem::path(input).filename().string();
  for (const char* ext : {".pcd.bin", ".pcd", ".ply", ".bin", ".npy"}) {
    const std::string e(ext);
    if (name.size() > e.size() && name.compare(name.size() - e.size(), e.size(), e) == 0) {
      name.resize(name.size() - e.size());
      break;
    }
  }
  return (std::filesystem::path(dir) / (name + ".labels.pcd")).string();
}

FileOutcome fail(FileOutcome o, const std::string& reason) {
  o.result.status = ClassificationStatus::Error;
  o.result.error = reason;
  return o;
}
}  // namespace

FileOutcome classifyFile(const std::string& path, const ClassifyJob& job) {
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

    HoughPlaneClassifier<pcl::PointXYZ> classifier(job.parameters);
    classifier.setVoteKernel(job.kernel);
    classifier.setInputCloud(cloud);
    if (job.roi) {
      // Crop in the levelled robot frame: the same rotation the classifier applies.
      const Eigen::Matrix3f R = classifier.getRobotFromSensorRotation();
      const auto& r = *job.roi;
      auto inside = std::make_shared<pcl::Indices>();
      for (int i = 0; i < static_cast<int>(cloud->size()); ++i) {
        const auto& p = (*cloud)[i];
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) continue;
        const Eigen::Vector3f q = R * Eigen::Vector3f(p.x, p.y, p.z);
        if (q.x() >= r[0] && q.x() <= r[1] && q.y() >= r[2] && q.y() <= r[3]) inside->push_back(i);
      }
      classifier.setIndices(inside);
    }
    classifier.classify(outcome.result);
    outcome.result.space.reset();  // the tool prints numbers only; free the accumulator early

    if (!job.labels_dir.empty() && outcome.result.status != ClassificationStatus::Error) {
      pcl::Indices drivable;
      if (outcome.result.passable) classifier.planeInliers(outcome.result, job.inlier_distance, drivable);
      pcl::PointCloud<pcl::PointXYZL> labels;
      labels.width = cloud->width;
      labels.height = cloud->height;
      labels.is_dense = cloud->is_dense;
      labels.resize(cloud->size());
      for (std::size_t i = 0; i < cloud->size(); ++i) {
        const auto& p = (*cloud)[i];
        labels[i].x = p.x;
        labels[i].y = p.y;
        labels[i].z = p.z;
        labels[i].label = 0;
      }
      for (const auto i : drivable) labels[i].label = 1;
      outcome.labels_file = labelsPathFor(path, job.labels_dir);
      outcome.labelled_drivable = drivable.size();
      if (!io::savePcdAtomically(outcome.labels_file, labels, error)) {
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
