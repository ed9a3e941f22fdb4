#pragma once
/// \file map_layers.h
/// \brief The layers of a TraversabilityMap: names, units and what NaN means in each.

#include <pcl_terrain/common/enum_names.h>

#include <array>
#include <cstddef>

namespace pcl_terrain {

/// \brief One float raster of a TraversabilityMap. Every layer holds NaN where the cell is unknown
/// (never seen, or forgotten when the rolling window left it).
enum class MapLayer : std::size_t {
  Elevation = 0,     ///< fused ground height, map frame [m]
  Variance,          ///< variance of Elevation [m^2]
  Count,             ///< points that fell into the cell over all scans [count]
  MaxHeight,         ///< highest point of the last scan that saw the cell, map frame [m]
  ObstacleHeight,    ///< height of the obstacle standing on the ground (0: none) [m]
  Slope,             ///< inclination of the ground from the neighbours' elevations [deg]
  Step,              ///< largest height difference to an 8-neighbour's ground [m]
  Roughness,         ///< spread of the ground points about the cell's height [m]
  Class,             ///< GroundCellClass as a number (1 floor, 2 ramp, 3 step, 4 obstacle)
  Cost,              ///< traversability cost in [0, 1]: 0 free, 1 lethal; NaN unknown
  LastSeen,          ///< time of the last scan that saw the cell [s]
  ObstacleEvidence,  ///< log-odds that an obstacle stands in the cell (> 0: obstacle)
  Driven,            ///< 1 where the robot's footprint has been, else NaN
  kCount             ///< number of layers (not a layer)
};

/// \brief Number of layers.
constexpr std::size_t kMapLayerCount = static_cast<std::size_t>(MapLayer::kCount);

/// \brief The layers' names: the GeoTIFF band descriptions, PCD fields and Python attributes.
constexpr std::array<const char*, kMapLayerCount> kMapLayerNames = {
    "elevation", "variance", "count", "max_height", "obstacle_height",   "slope", "step",
    "roughness", "class",    "cost",  "last_seen",  "obstacle_evidence", "driven"};

/// \brief The name of a layer (see kMapLayerNames).
constexpr const char* mapLayerName(MapLayer layer) {
  return kMapLayerNames[static_cast<std::size_t>(layer)];
}

}  // namespace pcl_terrain
