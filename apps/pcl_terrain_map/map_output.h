#pragma once
// --map DIR: the merged block map as DIR/map.pcd (block centres with height, level, confidence,
// observations) and, when the viz module is built, DIR/map.png (top view with the robot's path).
#include <pcl_terrain/stepfield/block_terrain_map.h>
#include <pcl_terrain/stepfield/height_levels.h>

#include <Eigen/Core>

#include <string>
#include <vector>

namespace pcl_terrain::apps {

/// Writes the map files into dir (created if missing), each atomically; the paths written go to
/// written. False with the reason in error when a file could not be written.
bool writeMapFiles(const BlockTerrainMap& map, const HeightLevels& levels,
                   const std::vector<Eigen::Vector3d>& path, const std::string& dir,
                   std::vector<std::string>& written, std::string& error);

}  // namespace pcl_terrain::apps
