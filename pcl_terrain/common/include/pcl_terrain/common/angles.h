#pragma once
/// \file angles.h
/// \brief Degree/radian conversion: the library takes radians (PCL's habit), the tools take
/// degrees.

#include <cmath>

namespace pcl_terrain {

/// \brief Degrees to radians.
constexpr double deg2rad(double deg) {
  return deg * M_PI / 180.0;
}
/// \brief Radians to degrees.
constexpr double rad2deg(double rad) {
  return rad * 180.0 / M_PI;
}

}  // namespace pcl_terrain
