#pragma once
/// \file coordinate_range.h
/// \brief Which coordinates are georeferenced (re-centred) and which are absurd (an input error):
/// the one rule every loader, tool and segmentation uses.
///
/// Range sensors deliver metres around the sensor. Survey and mapping clouds carry UTM (x ~ 5e5 m,
/// y ~ 5e6 m) or ECEF-like offsets (~6.4e6 m): float32 holds those only to 0.5 m, so they are
/// re-centred in double precision before anything else. Beyond 1e7 m no terrestrial frame reaches:
/// such a value is a corrupt file.

#include <Eigen/Core>

#include <cstddef>
#include <string>

namespace pcl_terrain {

/// \brief Finite coordinates of larger magnitude are an input error [m].
constexpr double kAbsurdCoordinate = 1e7;
/// \brief Clouds with a finite coordinate of larger magnitude are re-centred [m].
constexpr double kLargeCoordinate = 1e4;

/// \brief Bounding box of a cloud's finite points, accumulated in double precision, and the rule
/// above.
class CoordinateRange {
 public:
  /// \brief Adds point index i [m]; NaN coordinates (no return) are skipped, infinite ones
  /// remembered.
  void add(std::size_t i, double x, double y, double z);
  /// \brief True if no finite point was added.
  bool empty() const { return finite_ == 0; }
  /// \brief Largest finite |coordinate| [m].
  double maxAbs() const { return max_abs_; }
  /// \brief True (with a reason naming the point) for an infinite or absurd coordinate.
  bool absurd(std::string& reason) const;
  /// \brief What to subtract: zero unless maxAbs() > kLargeCoordinate, else the bounding-box centre
  /// rounded to whole metres (so re-centred files stay readable) [m].
  Eigen::Vector3d recentringOffset() const;

 private:
  Eigen::Vector3d lo_ = Eigen::Vector3d::Constant(1e300), hi_ = Eigen::Vector3d::Constant(-1e300);
  double max_abs_ = 0.0;
  std::size_t finite_ = 0;
  std::size_t worst_ = 0;  // point of max_abs_
  int worst_axis_ = 0;
  bool infinite_ = false;
  std::size_t infinite_point_ = 0;
  int infinite_axis_ = 0;
};

}  // namespace pcl_terrain
