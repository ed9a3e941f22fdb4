/// \file block_region.cpp
/// \brief Regions and the footprint in robot-relative cells; pattern names of the detector files.

#include <pcl_terrain/driving/block_feature_detector.h>

namespace pcl_terrain {

bool BlockRegion::contains(double x, double y, double cell) const {
  const double f = x / cell, l = y / cell;
  return f >= forward_min && f < forward_max && l >= left_min && l < left_max;
}

BlockRegion RobotFootprint::region() const {
  return {centre_forward_cells - 0.5 * length_cells, centre_forward_cells + 0.5 * length_cells, -0.5 * width_cells,
          0.5 * width_cells};
}

std::string blockPatternName(BlockPattern p) {
  switch (p) {
    case BlockPattern::TallBlock: return "tall_block";
    case BlockPattern::Hole: return "hole";
    case BlockPattern::Gap: return "gap";
    case BlockPattern::Ridge: return "ridge";
    case BlockPattern::Rut: return "rut";
    case BlockPattern::HighBlock: return "high_block";
    case BlockPattern::StepUp: return "step_up";
    case BlockPattern::StepDown: return "step_down";
    case BlockPattern::Unobserved: return "unobserved";
  }
  return "unknown";
}

}  // namespace pcl_terrain
