#pragma once
/// \file hough_space_settings.h
/// \brief Discretisation of the plane parameter space (rho_x, rho_y, d) of seed 000, section 2.4.

#include <pcl_terrain/common/angles.h>

namespace pcl_terrain {

/// \brief Minimum, maximum and resolution of the three Hough axes. Defaults are the seed's.
///
/// Angles are sampled at k * angular_resolution for every integer k with the sample inside
/// [min, max] (the seed writes "min + k * resolution"; the two agree whenever min is a multiple of
/// the resolution, as all of the seed's settings are, and aligning to zero guarantees that the
/// floor, rho = 0, is always a sample whatever resolution a user picks). Distances are binned on
/// [d_min, d_max) in steps of d_resolution; votes outside are dropped.
struct HoughSpaceSettings {
  double rho_x_min = deg2rad(-45.0);  ///< \brief smallest pitch-like angle [rad]
  double rho_x_max = deg2rad(18.0);   ///< \brief largest pitch-like angle, > 0 is downhill [rad]
  double rho_y_min = deg2rad(-45.0);  ///< \brief smallest roll-like angle [rad]
  double rho_y_max = deg2rad(45.0);   ///< \brief largest roll-like angle [rad]
  double angular_resolution = deg2rad(9.0);  ///< \brief angle step, the seed's finest [rad]
  double d_min = -1.0;                       ///< \brief lower edge of the first distance bin [m]
  double d_max = 2.0;                        ///< \brief upper edge of the last distance bin [m]
  double d_resolution = 0.1;                 ///< \brief width of a distance bin [m]

  /// \brief Throws std::invalid_argument naming the first impossible value (empty range,
  /// resolution <= 0, |angle| >= 90 deg, a range that holds no sample, more than 4096 distance
  /// bins).
  void validate() const;
};

}  // namespace pcl_terrain
