#include "pcl_terrain/hough/ground_cell.h"

#include <pcl_terrain/common/enum_names.h>

#include <cmath>

namespace pcl_terrain {
namespace {
constexpr EnumName<GroundCellClass> kNames[] = {{GroundCellClass::Unknown, "unknown"},
                                                {GroundCellClass::Floor, "floor"},
                                                {GroundCellClass::Ramp, "ramp"},
                                                {GroundCellClass::Step, "step"},
                                                {GroundCellClass::Obstacle, "obstacle"}};
}  // namespace

const char* toString(GroundCellClass c) {
  return enumName(kNames, c, "unknown");
}

std::optional<GroundCellClass> groundCellClassFromString(const std::string& name) {
  return enumFromName(kNames, name);
}

double HeightPlane::incline() const {
  return std::atan(std::hypot(a, b));
}

}  // namespace pcl_terrain
