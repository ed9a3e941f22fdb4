// The ground tool's picture plugin (libpcl_terrain_ground_pictures.so, linked with the viz
// module): --grid's PNG of one scan. The tool loads it only when a picture is asked for
// (ground_pictures.cpp).
#include "ground_png.h"

#include <pcl_terrain/viz/image_io.h>
#include <pcl_terrain/viz/traversability_view.h>

#include <cstdio>
#include <filesystem>

extern "C" bool pcl_terrain_ground_grid_png(const pcl_terrain::TraversabilityGrid& grid,
                                            const pcl_terrain::apps::GroundOutcome& o,
                                            const std::string& path, std::string& error) {
  using namespace pcl_terrain;
  viz::TraversabilityViewSettings options;
  options.title = std::filesystem::path(o.file).filename().string();
  char line[160];
  std::snprintf(line, sizeof(line),
                "%zu of %zu points ground, %zu cells, %zu passable, sensor %.2f m above the ground",
                o.result.ground_points, o.result.points, o.result.cells, o.result.passable_cells,
                o.result.sensor_height);
  options.subtitle = line;
  return viz::writePng(viz::renderTraversabilityGrid(grid, options).image(), path, &error);
}
