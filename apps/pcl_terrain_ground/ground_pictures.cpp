// The ground tool's side of its pictures: each call goes to the picture plugin (ground_png.cpp,
// map_png.cpp), loaded on first use, so a run without --grid-png or --map pictures never loads VTK.
#include "ground_png.h"
#include "map_png.h"

#include <pcl_terrain/apps/tool_plugin.h>

namespace pcl_terrain::apps {

namespace {
constexpr const char* kPlugin = "pcl_terrain_ground_pictures";
constexpr const char* kNoViz = "this build has no viz module";
}  // namespace

bool gridPngAvailable() {
#ifdef PCL_TERRAIN_GROUND_PNG
  return true;
#else
  return false;
#endif
}

bool mapPngAvailable() {
  return gridPngAvailable();
}

bool writeGridPng(const TraversabilityGrid& grid, const GroundOutcome& outcome,
                  const std::string& path, std::string& error) {
  if (!gridPngAvailable()) {
    error = kNoViz;
    return false;
  }
  using Draw =
      bool (*)(const TraversabilityGrid&, const GroundOutcome&, const std::string&, std::string&);
  const Draw draw = toolPluginFunction<Draw>(kPlugin, "pcl_terrain_ground_grid_png", error);
  return draw && draw(grid, outcome, path, error);
}

bool writeMapPng(const TraversabilityMap& map, const std::string& path, std::string& error) {
  if (!mapPngAvailable()) {
    error = kNoViz;
    return false;
  }
  using Draw = bool (*)(const TraversabilityMap&, const std::string&, std::string&);
  const Draw draw = toolPluginFunction<Draw>(kPlugin, "pcl_terrain_ground_map_png", error);
  return draw && draw(map, path, error);
}

}  // namespace pcl_terrain::apps
