#pragma once
/// \file terrain_classification.h
/// \brief The result of one Hough classification.

#include <pcl_terrain/common/terrain_class.h>
#include <pcl_terrain/hough/plane_hough_space.h>

#include <pcl/ModelCoefficients.h>

#include <cstddef>
#include <string>

namespace pcl_terrain {

/// \brief A plane in the seed's parameters, in the levelled robot frame with origin at the sensor.
struct HoughPlane {
  double rho_x = 0.0;  ///< \brief pitch-like angle, > 0 falls away ahead [rad]
  double rho_y = 0.0;  ///< \brief roll-like angle [rad]
  double d = 0.0;      ///< \brief signed distance n.p of the plane [m] (floor: -sensor height)
  /// \brief Unit normal of the plane (see planeNormal()).
  Eigen::Vector3d normal() const;
  /// \brief As pcl::ModelCoefficients {a, b, c, d'} with a x + b y + c z + d' = 0 (d' = -d).
  pcl::ModelCoefficients coefficients() const;
  /// \brief Combined inclination against the horizontal [rad].
  double inclination() const;
};

/// \brief Everything Algorithm 3 decided and why.
struct TerrainClassification {
  Status status = Status::Error;  ///< \brief ok / insufficient data / error
  std::string error;              ///< \brief why status is not ok (empty when ok)
  /// \brief meaningful only when status is ok
  TerrainClass terrain_class = TerrainClass::Obstacle;
  bool passable = false;  ///< \brief drivable under the PassabilityLimits
  HoughPlane bin_plane;   ///< \brief centre of the winning bin (bin_max)
  HoughPlane plane;       ///< \brief winning plane refined from the points that voted for bin_max
  HoughBin max_bin;       ///< \brief address of bin_max
  HoughBin floor_bin;     ///< \brief address of the robot's own floor bin (invalid if outside)
  std::size_t floor_hits = 0;  ///< \brief hits of the floor bin [count]
  std::size_t max_hits = 0;    ///< \brief hits of bin_max [count]
  std::size_t peak_bins = 0;   ///< \brief bins with more than t_m * max_hits [count]
  std::size_t points = 0;      ///< \brief finite points that voted (#PC) [count]
  /// \brief points near the refined plane, estimated from the refinement's sample [count]
  std::size_t plane_inliers = 0;
  /// \brief height of the refined plane under the robot above its floor: plateau > 0, canyon < 0
  /// [m]
  double step_height = 0.0;
  double inclination = 0.0;  ///< \brief combined inclination of the refined plane [rad]
  /// \brief obstacle check: share of look-ahead points off both support planes (0 if not run)
  /// [fraction]
  double off_plane_share = 0.0;
  bool obstacle_by_check = false;  ///< \brief the obstacle check overrode Algorithm 3's class
  /// \brief obstacle check: the standing-off points form one drivable plane, so the check cannot
  /// fire
  bool off_plane_is_terrain = false;
  double time_ms = 0.0;             ///< \brief voting plus decision, not loading [ms]
  PlaneHoughSpace::ConstPtr space;  ///< \brief the accumulator, for viewing
};

}  // namespace pcl_terrain
