#include <pcl_terrain/stepfield/planar_pose.h>

#include <cmath>

namespace pcl_terrain {

double wrapAngle(double a) {
  const double r = std::remainder(a, 2.0 * M_PI);  // in [-pi, pi]
  return r <= -M_PI ? r + 2.0 * M_PI : r;
}

Eigen::Vector2d PlanarPose::apply(const Eigen::Vector2d& p) const {
  const double c = std::cos(yaw), s = std::sin(yaw);
  return {c * p.x() - s * p.y() + x, s * p.x() + c * p.y() + y};
}

PlanarPose PlanarPose::inverse() const {
  const double c = std::cos(yaw), s = std::sin(yaw);
  return {-(c * x + s * y), -(-s * x + c * y), wrapAngle(-yaw)};
}

PlanarPose PlanarPose::compose(const PlanarPose& next) const {
  const Eigen::Vector2d t = apply({next.x, next.y});
  return {t.x(), t.y(), wrapAngle(yaw + next.yaw)};
}

double PlanarPose::distance() const {
  return std::hypot(x, y);
}

}  // namespace pcl_terrain
