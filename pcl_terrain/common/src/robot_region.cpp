#include "pcl_terrain/common/robot_region.h"

#include <cmath>
#include <stdexcept>

namespace pcl_terrain {

void RobotRegion::validate() const {
  if (!std::isfinite(x_min) || !std::isfinite(x_max) || !std::isfinite(y_min) ||
      !std::isfinite(y_max))
    throw std::invalid_argument("region of interest: values must be finite [m]");
  if (!(x_min < x_max) || !(y_min < y_max))
    throw std::invalid_argument("region of interest: need x_min < x_max and y_min < y_max [m]");
}

}  // namespace pcl_terrain
