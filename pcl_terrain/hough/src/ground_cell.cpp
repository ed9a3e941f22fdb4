#include "pcl_terrain/hough/ground_cell.h"

#include <cmath>

namespace pcl_terrain {

const char* toString(GroundCellClass c) {
  switch (c) {
    case GroundCellClass::Unknown:
      return "unknown";
    case GroundCellClass::Floor:
      return "floor";
    case GroundCellClass::Ramp:
      return "ramp";
    case GroundCellClass::Step:
      return "step";
    case GroundCellClass::Obstacle:
      return "obstacle";
  }
  return "unknown";
}

std::optional<GroundCellClass> groundCellClassFromString(const std::string& name) {
  for (const GroundCellClass c :
       {GroundCellClass::Unknown, GroundCellClass::Floor, GroundCellClass::Ramp,
        GroundCellClass::Step, GroundCellClass::Obstacle})
    if (name == toString(c)) return c;
  return std::nullopt;
}

double HeightPlane::incline() const {
  return std::atan(std::hypot(a, b));
}

}  // namespace pcl_terrain
