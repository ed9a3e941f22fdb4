#pragma once
// The map's picture (needs the viz module; without it mapPngAvailable() is false).
#include <pcl_terrain/ground/traversability_map.h>

#include <string>

namespace pcl_terrain::apps {

/// True when this build can draw the map (the viz module was built).
bool mapPngAvailable();

/// Draws the map's cost with legend, scale bar and path to path (a PNG).
bool writeMapPng(const TraversabilityMap& map, const std::string& path, std::string& error);

}  // namespace pcl_terrain::apps
