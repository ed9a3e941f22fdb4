#pragma once
// One input file through pcl_terrain::HoughTerrainPipeline: load, check, classify, drivable points,
// optionally the label and split files.
#include <pcl_terrain/hough/hough_terrain_pipeline.h>

#include <string>
#include <vector>

namespace pcl_terrain::apps {

/// Settings shared by every file of a batch.
struct ClassifyJob {
  HoughTerrainSettings pipeline;  // classifier, mount, region of interest, inlier band, kernel
  std::string labels_dir;         // empty: no label clouds
  std::string split_dir;          // empty: no ground / nonground clouds
};

/// What happened to one file.
struct FileOutcome {
  std::string file;
  TerrainClassification result;  // status Error with result.error set when the file failed
  std::size_t drivable_points = 0;
  // Files written for it, in this order: --labels, then --split's ground and non-ground clouds.
  std::vector<std::string> outputs;
};

/// One file; never throws: every failure becomes status Error with a reason. output_stem names the
/// label and split files (DIR/<output_stem>.labels.pcd, .ground.pcd, .nonground.pcd), unique within
/// the batch.
FileOutcome classifyFile(const std::string& path, const std::string& output_stem,
                         const ClassifyJob& job);

}  // namespace pcl_terrain::apps
