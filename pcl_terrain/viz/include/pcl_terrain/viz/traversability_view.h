#pragma once
/// \file traversability_view.h
/// \brief The traversability grid of HoughGroundSegmentation as a top-down picture a person reads
/// at a glance: cells coloured by class (darker where not passable), range rings, the sensor, a
/// legend.

#include <pcl_terrain/ground/traversability_grid.h>
#include <pcl_terrain/viz/canvas.h>

#include <string>

namespace pcl_terrain::viz {

/// \brief What to draw besides the grid.
struct TraversabilityViewSettings {
  int map_size = 760;  ///< \brief side of the square map [px]
  double reach = 0.0;  ///< \brief half the side of the map [m]; 0: the farthest cell holding points
  std::string title;   ///< \brief first line of the caption (the input's name)
  std::string subtitle;  ///< \brief second line (counts)
};

/// \brief Draws the grid in memory (no display needed): x forward is up, y left is left, the sensor
/// at the centre. Throws std::invalid_argument if map_size is below 100 px.
Canvas renderTraversabilityGrid(const TraversabilityGrid& grid,
                                const TraversabilityViewSettings& options);

/// \brief Colour of a class; darker when not passable (white for cells without points).
Rgb traversabilityColour(const GroundCell& cell);

}  // namespace pcl_terrain::viz
