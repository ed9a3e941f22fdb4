#include "pcl_terrain/hough/terrain_classification.h"

#include <algorithm>
#include <cmath>

namespace pcl_terrain {

Eigen::Vector3d HoughPlane::normal() const {
  // Same direction as planeNormal(), in double: refined planes are not on the float sample grid.
  const Eigen::Vector3d n(std::sin(rho_x) * std::cos(rho_y), std::cos(rho_x) * std::sin(rho_y),
                          std::cos(rho_x) * std::cos(rho_y));
  return n.normalized();
}

pcl::ModelCoefficients HoughPlane::coefficients() const {
  const Eigen::Vector3d n = normal();
  pcl::ModelCoefficients c;
  c.values = {static_cast<float>(n.x()), static_cast<float>(n.y()), static_cast<float>(n.z()),
              static_cast<float>(-d)};
  return c;
}

double HoughPlane::inclination() const {
  return std::acos(std::clamp(normal().z(), -1.0, 1.0));
}

}  // namespace pcl_terrain
