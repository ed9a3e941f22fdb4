#pragma once
// --grid DIR's picture: the traversability grid as a PNG (only with the viz module; without it
// writeGridPng fails with a reason and main refuses --grid-png).
#include "ground_job.h"

#include <string>

namespace pcl_terrain::apps {

/// True if this build can draw the grid (the viz module is there).
bool gridPngAvailable();

/// Draws the grid of one outcome and writes it atomically to path; false with the reason in error.
bool writeGridPng(const TraversabilityGrid& grid, const GroundOutcome& outcome,
                  const std::string& path, std::string& error);

}  // namespace pcl_terrain::apps
