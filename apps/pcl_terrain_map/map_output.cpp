#include "map_output.h"

#include <pcl_terrain/common/atomic_write.h>
#ifdef PCL_TERRAIN_MAP_PNG
#include <pcl_terrain/viz/image_io.h>
#include <pcl_terrain/viz/stepfield_views.h>
#endif

#include <pcl/io/impl/pcd_io.hpp>
#include <pcl/io/pcd_io.h>

#include <filesystem>

namespace pcl_terrain::apps {

bool writeMapFiles(const BlockTerrainMap& map, const HeightLevels& levels,
                   const std::vector<Eigen::Vector3d>& path, const std::string& dir,
                   std::vector<std::string>& written, std::string& error) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  const pcl::PointCloud<MapBlockPoint> cloud = map.toCloud(levels);
  const std::string pcd = (std::filesystem::path(dir) / "map.pcd").string();
  const bool ok = io::writeFileAtomically(
      pcd, [&](const std::string& tmp) { return pcl::PCDWriter().writeBinary(tmp, cloud) == 0; },
      error);
  if (!ok) return false;
  written.push_back(pcd);
#ifdef PCL_TERRAIN_MAP_PNG
  std::vector<Block> blocks;
  for (const MapBlock& m : map.blocksInMapFrame()) blocks.push_back(m.block);
  viz::ViewOptions options;
  options.width = 1024;
  options.height = 720;
  options.title = "pcl_terrain_map";
  const std::string png = (std::filesystem::path(dir) / "map.png").string();
  try {
    if (!viz::writePng(viz::renderBlockMap(blocks, levels, path, options).image(), png, &error))
      return false;
  } catch (const std::exception& e) {
    error = std::string("map picture: ") + e.what();
    return false;
  }
  written.push_back(png);
#endif
  return true;
}

}  // namespace pcl_terrain::apps
