#include "map_png.h"

#ifdef PCL_TERRAIN_GROUND_PNG
#include <pcl_terrain/viz/image_io.h>
#include <pcl_terrain/viz/traversability_map_view.h>
#endif

#include <cstdio>

namespace pcl_terrain::apps {

#ifdef PCL_TERRAIN_GROUND_PNG
bool mapPngAvailable() {
  return true;
}

bool writeMapPng(const TraversabilityMap& map, const std::string& path, std::string& error) {
  viz::TraversabilityMapViewOptions options;
  options.title = "traversability map";
  char line[160];
  std::snprintf(line, sizeof(line), "%zu scans, %zu cells with ground", map.path().size(),
                map.knownCells());
  options.subtitle = line;
  return viz::writePng(viz::renderTraversabilityMap(map, options).image(), path, &error);
}
#else
bool mapPngAvailable() {
  return false;
}

bool writeMapPng(const TraversabilityMap&, const std::string&, std::string& error) {
  error = "this build has no viz module";
  return false;
}
#endif

}  // namespace pcl_terrain::apps
