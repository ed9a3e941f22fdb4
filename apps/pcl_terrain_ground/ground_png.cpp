#include "ground_png.h"

#ifdef PCL_TERRAIN_GROUND_PNG
#include <pcl_terrain/viz/image_io.h>
#include <pcl_terrain/viz/traversability_view.h>
#endif

#include <cstdio>
#include <filesystem>

namespace pcl_terrain::apps {

#ifdef PCL_TERRAIN_GROUND_PNG
bool gridPngAvailable() {
  return true;
}

bool writeGridPng(const TraversabilityGrid& grid, const GroundOutcome& o, const std::string& path,
                  std::string& error) {
  viz::TraversabilityViewOptions options;
  options.title = std::filesystem::path(o.file).filename().string();
  char line[160];
  std::snprintf(line, sizeof(line),
                "%zu of %zu points ground, %zu cells, %zu passable, sensor %.2f m above the ground",
                o.result.ground_points, o.result.points, o.result.cells, o.result.passable_cells,
                o.result.sensor_height);
  options.subtitle = line;
  return viz::writePng(viz::renderTraversabilityGrid(grid, options).image(), path, &error);
}
#else
bool gridPngAvailable() {
  return false;
}

bool writeGridPng(const TraversabilityGrid&, const GroundOutcome&, const std::string&,
                  std::string& error) {
  error = "this build has no viz module";
  return false;
}
#endif

}  // namespace pcl_terrain::apps
