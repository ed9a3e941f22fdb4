#pragma once
/// \file traversability_map_view.h
/// \brief A TraversabilityMap as a top-down picture: cells coloured by cost (unknown apart), the
/// robot's path, a colour-bar legend and a scale bar. Draws in memory, no display needed.

#include <pcl_terrain/ground/traversability_map.h>
#include <pcl_terrain/viz/canvas.h>

#include <string>

namespace pcl_terrain::viz {

/// \brief What to draw besides the cells.
struct TraversabilityMapViewSettings {
  int max_side = 900;    ///< \brief longer side of the map area [px]; cells are scaled to fit
  std::string title;     ///< \brief first caption line
  std::string subtitle;  ///< \brief second caption line (counts)
};

/// \brief Draws the map north up (map +x to the right, +y up). Throws std::invalid_argument if
/// max_side is below 100 px.
Canvas renderTraversabilityMap(const TraversabilityMap& map,
                               const TraversabilityMapViewSettings& options);

/// \brief Colour of a cost in [0, 1]: green (free) through yellow to red (lethal); grey for NaN.
Rgb costColour(float cost);

}  // namespace pcl_terrain::viz
