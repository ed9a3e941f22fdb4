#include "pcl_terrain/common/coordinate_range.h"

#include <cmath>
#include <cstdio>

namespace pcl_terrain {

void CoordinateRange::add(std::size_t i, double x, double y, double z) {
  const double v[3] = {x, y, z};
  if (std::isnan(x) || std::isnan(y) || std::isnan(z)) return;
  for (int a = 0; a < 3; ++a) {
    if (std::isinf(v[a])) {
      if (!infinite_) {
        infinite_ = true;
        infinite_point_ = i;
        infinite_axis_ = a;
      }
      return;
    }
  }
  ++finite_;
  for (int a = 0; a < 3; ++a) {
    lo_[a] = std::min(lo_[a], v[a]);
    hi_[a] = std::max(hi_[a], v[a]);
    if (std::fabs(v[a]) > max_abs_) {
      max_abs_ = std::fabs(v[a]);
      worst_ = i;
      worst_axis_ = a;
    }
  }
}

bool CoordinateRange::absurd(std::string& reason) const {
  static const char* kAxis[3] = {"x", "y", "z"};
  char buf[160];
  reason.clear();
  if (infinite_) {
    std::snprintf(buf, sizeof(buf), "point %zu has an infinite %s", infinite_point_,
                  kAxis[infinite_axis_]);
  } else if (max_abs_ > kAbsurdCoordinate) {
    std::snprintf(buf, sizeof(buf), "point %zu has |%s| = %.3g m (limit %.3g m)", worst_,
                  kAxis[worst_axis_], max_abs_, kAbsurdCoordinate);
  } else {
    return false;
  }
  reason = buf;
  return true;
}

Eigen::Vector3d CoordinateRange::recentringOffset() const {
  if (empty() || !(max_abs_ > kLargeCoordinate)) return Eigen::Vector3d::Zero();
  const Eigen::Vector3d centre = 0.5 * (lo_ + hi_);
  return {std::round(centre.x()), std::round(centre.y()), std::round(centre.z())};
}

}  // namespace pcl_terrain
