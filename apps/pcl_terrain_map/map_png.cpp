// The map tool's picture plugin (libpcl_terrain_map_pictures.so, linked with the viz module):
// the merged block map seen from above with the robot's path, DIR/map.png.
#include <pcl_terrain/stepfield/block_terrain_map.h>
#include <pcl_terrain/stepfield/height_levels.h>
#include <pcl_terrain/viz/image_io.h>
#include <pcl_terrain/viz/stepfield_views.h>

#include <Eigen/Core>

#include <exception>
#include <string>
#include <vector>

extern "C" bool pcl_terrain_map_png(const pcl_terrain::BlockTerrainMap& map,
                                    const pcl_terrain::HeightLevels& levels,
                                    const std::vector<Eigen::Vector3d>& path,
                                    const std::string& png, std::string& error) {
  using namespace pcl_terrain;
  std::vector<Block> blocks;
  for (const MapBlock& m : map.blocksInMapFrame()) blocks.push_back(m.block);
  viz::ViewSettings options;
  options.width = 1024;
  options.height = 720;
  options.title = "pcl_terrain_map";
  try {
    return viz::writePng(viz::renderBlockMap(blocks, levels, path, options).image(), png, &error);
  } catch (const std::exception& e) {
    error = std::string("map picture: ") + e.what();
    return false;
  }
}
