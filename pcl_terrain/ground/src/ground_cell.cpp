#include "pcl_terrain/ground/ground_cell.h"

#include <cmath>

namespace pcl_terrain {
double HeightPlane::incline() const {
  return std::atan(std::hypot(a, b));
}

}  // namespace pcl_terrain
