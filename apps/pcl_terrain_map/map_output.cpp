#include "map_output.h"

#include <pcl_terrain/apps/tool_plugin.h>
#include <pcl_terrain/common/pcd_writer.h>

#include <filesystem>

namespace pcl_terrain::apps {

bool writeMapFiles(const BlockTerrainMap& map, const HeightLevels& levels,
                   const std::vector<Eigen::Vector3d>& path, const std::string& dir,
                   std::vector<std::string>& written, std::string& error) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  const pcl::PointCloud<MapBlockPoint> cloud = map.toCloud(levels);
  const std::string pcd = (std::filesystem::path(dir) / "map.pcd").string();
  if (!io::savePcdAtomically(pcd, cloud, io::PcdData::Binary, error)) return false;
  written.push_back(pcd);
#ifdef PCL_TERRAIN_MAP_PNG
  // Drawn by the tool's picture plugin (map_png.cpp), loaded here, not at start-up.
  const std::string png = (std::filesystem::path(dir) / "map.png").string();
  using Draw = bool (*)(const BlockTerrainMap&, const HeightLevels&,
                        const std::vector<Eigen::Vector3d>&, const std::string&, std::string&);
  const Draw draw =
      toolPluginFunction<Draw>("pcl_terrain_map_pictures", "pcl_terrain_map_png", error);
  if (!draw || !draw(map, levels, path, png, error)) return false;
  written.push_back(png);
#endif
  return true;
}

}  // namespace pcl_terrain::apps
