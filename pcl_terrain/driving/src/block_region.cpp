/// \file block_region.cpp
/// \brief Regions and the footprint in robot-relative cells.

#include <pcl_terrain/driving/block_feature_detector.h>

namespace pcl_terrain {

bool BlockRegion::contains(double x, double y, double cell) const {
  // Centres computed as k * cell come back from the division a few ulps off k: shift every
  // coordinate by the same tiny amount so a centre on a bound is in at the min and out at the max.
  constexpr double kTolerance = 1e-9;  // [cells]
  const double f = x / cell + kTolerance, l = y / cell + kTolerance;
  return f >= forward_min && f < forward_max && l >= left_min && l < left_max;
}

BlockRegion RobotFootprint::region() const {
  return {centre_forward_cells - 0.5 * length_cells, centre_forward_cells + 0.5 * length_cells,
          -0.5 * width_cells, 0.5 * width_cells};
}

}  // namespace pcl_terrain
