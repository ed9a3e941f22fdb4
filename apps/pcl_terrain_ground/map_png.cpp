// The ground tool's picture plugin, continued: --map's PNG of the whole drive.
#include "map_png.h"

#include <pcl_terrain/viz/image_io.h>
#include <pcl_terrain/viz/traversability_map_view.h>

#include <cstdio>

extern "C" bool pcl_terrain_ground_map_png(const pcl_terrain::TraversabilityMap& map,
                                           const std::string& path, std::string& error) {
  using namespace pcl_terrain;
  viz::TraversabilityMapViewSettings options;
  options.title = "traversability map";
  char line[160];
  std::snprintf(line, sizeof(line), "%zu scans, %zu cells with ground", map.path().size(),
                map.knownCells());
  options.subtitle = line;
  return viz::writePng(viz::renderTraversabilityMap(map, options).image(), path, &error);
}
