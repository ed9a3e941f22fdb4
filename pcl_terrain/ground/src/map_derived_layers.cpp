/// \file map_derived_layers.cpp
/// \brief The layers derived from the fused ones after each scan: slope, step, class and cost.

#include "pcl_terrain/ground/traversability_map.h"

#include <pcl_terrain/common/angles.h>
#include <pcl_terrain/ground/ground_cell.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace pcl_terrain {

namespace {
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
float classValue(GroundCellClass c) {
  return static_cast<float>(static_cast<int>(c));
}
}  // namespace

void TraversabilityMap::updateDerived() {
  // The touched cells and one ring around them: a neighbour's elevation changes their slope/step.
  const int c0 = std::max(0, bbox_[0] - 1), r0 = std::max(0, bbox_[1] - 1);
  const int c1 = std::min(cols_ - 1, bbox_[2] + 1), r1 = std::min(rows_ - 1, bbox_[3] + 1);
  for (int r = r0; r <= r1; ++r)
    for (int c = c0; c <= c1; ++c) deriveCell(c, r);
}

void TraversabilityMap::deriveCell(int col, int row) {
  const long i = storageIndex(col, row);
  const float e = cellValue(MapLayer::Elevation, i);
  const float ev = cellValue(MapLayer::ObstacleEvidence, i);
  const bool obstacle = ev > 0.f;  // NaN compares false: never seen
  const bool driven = cellValue(MapLayer::Driven, i) == 1.f;
  float slope = kNaN, step = kNaN, cls = kNaN, cost = kNaN;
  if (!std::isnan(e)) {
    // Elevations of the 8 neighbours in map order (NaN outside the window or unknown).
    auto nb = [&](int dc, int dr) {
      const int c = col + dc, r = row + dr;
      if (c < 0 || r < 0 || c >= cols_ || r >= rows_) return kNaN;
      return cellValue(MapLayer::Elevation, storageIndex(c, r));
    };
    const float res = static_cast<float>(settings_.resolution);
    // Central differences where both sides are known, one-sided where one is.
    auto derivative = [&](float lo, float hi) {
      if (!std::isnan(lo) && !std::isnan(hi)) return (hi - lo) / (2.f * res);
      if (!std::isnan(hi)) return (hi - e) / res;
      if (!std::isnan(lo)) return (e - lo) / res;
      return 0.f;
    };
    const float gx = derivative(nb(-1, 0), nb(1, 0)), gy = derivative(nb(0, -1), nb(0, 1));
    slope = static_cast<float>(rad2deg(std::atan(std::hypot(gx, gy))));
    step = 0.f;
    for (int dr = -1; dr <= 1; ++dr)
      for (int dc = -1; dc <= 1; ++dc) {
        const float en = nb(dc, dr);
        if (!std::isnan(en)) step = std::max(step, std::abs(en - e));
      }
    const float rough = cellValue(MapLayer::Roughness, i);
    if (obstacle)
      cls = classValue(GroundCellClass::Obstacle);
    else if (step > settings_.max_step)
      cls = classValue(GroundCellClass::Step);
    else if (slope > settings_.ramp_slope)
      cls = classValue(GroundCellClass::Ramp);
    else
      cls = classValue(GroundCellClass::Floor);
    // Each limit maps its measure linearly to [0, 1]; the worst one is the cell's cost.
    cost =
        std::max({slope / static_cast<float>(settings_.max_slope),
                  step / static_cast<float>(settings_.max_step),
                  std::isnan(rough) ? 0.f : rough / static_cast<float>(settings_.max_roughness)});
    cost = std::min(cost, 1.f);
  }
  if (obstacle) {
    cls = classValue(GroundCellClass::Obstacle);
    cost = 1.f;
  } else if (driven) {
    // The robot has stood here: drivable whatever the heights said (a curb under a wheel edge).
    if (std::isnan(cls)) cls = classValue(GroundCellClass::Floor);
    cost = 0.f;
  }
  cell(MapLayer::Slope, i) = slope;
  cell(MapLayer::Step, i) = step;
  cell(MapLayer::Class, i) = cls;
  cell(MapLayer::Cost, i) = cost;
}

}  // namespace pcl_terrain
