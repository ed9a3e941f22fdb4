#pragma once
// One input file through the classifier: load, crop, classify, optionally write labels.
#include <pcl_terrain/hough/decision_thresholds.h>
#include <pcl_terrain/hough/terrain_classification.h>

#include <array>
#include <optional>
#include <string>

namespace pcl_terrain::apps {

/// Settings shared by every file of a batch.
struct ClassifyJob {
  HoughClassifierParameters parameters;
  std::optional<std::array<double, 4>> roi;  // xmin, xmax, ymin, ymax in the levelled robot frame [m]
  std::string labels_dir;                    // empty: no label clouds
  double inlier_distance = 0.1;              // band around the drivable plane for labels [m]
  VoteKernel kernel = VoteKernel::Auto;
};

/// What happened to one file.
struct FileOutcome {
  std::string file;
  TerrainClassification result;  // status Error with result.error set when the file failed
  std::string labels_file;       // written label cloud, if any
  std::size_t labelled_drivable = 0;
};

/// Never throws: every failure becomes status Error with a reason.
FileOutcome classifyFile(const std::string& path, const ClassifyJob& job);

}  // namespace pcl_terrain::apps
