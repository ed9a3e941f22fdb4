#pragma once
/// \file hough_decision.h
/// \brief Algorithm 3 and plane refinement on an already filled Hough space (no point type
/// involved).

#include <pcl_terrain/hough/decision_thresholds.h>
#include <pcl_terrain/hough/terrain_classification.h>
#include <pcl_terrain/hough/vote_kernel.h>

namespace pcl_terrain {

/// \brief Fills result (class, passable, planes, hits, peak bins) from a filled space.
/// \param space the accumulator after voting with pts
/// \param pts the points that voted, in the levelled robot frame [m]
/// \param parameters thresholds, limits and sensor height
/// \param result receives everything but time_ms and space
/// \param num_points #PC, the finite points among pts (default: all of pts)
void decideTerrainClass(const PlaneHoughSpace& space, const VotePoints& pts,
                        const HoughClassifierSettings& parameters, TerrainClassification& result,
                        std::size_t num_points = static_cast<std::size_t>(-1));

/// \brief Least-squares plane through the points that voted for bin, refined once more from the
/// points within band [m] of that fit. Returns the bin's own plane if fewer than 3 points voted.
/// Each pass examines an evenly strided sample of at most a few thousand points (all points of
/// smaller clouds), so the cost does not grow with the frame.
/// \param inliers receives the number of points of the final fit, scaled up from the sample
HoughPlane refinePlane(const PlaneHoughSpace& space, const HoughBin& bin, const VotePoints& pts,
                       double band, std::size_t& inliers, double& mean_z);

/// \brief Share of the points within check.look_ahead [m] (horizontal) of the sensor that lie more
/// than check.min_height [m] above both, or below both, the robot's floor (z = -sensor_height [m])
/// and plane (ignored if steeper than check.max_support_incline). Examines an evenly strided sample
/// of at most a few thousand points; 0 if none is in reach.
double offPlaneShare(const VotePoints& pts, const HoughPlane& plane, double sensor_height,
                     const ObstacleCheck& check);

/// \brief What the obstacle check measured: the share of offPlaneShare and whether the standing-off
/// points fit one plane within check.max_terrain_rms [m] inclined at most max_incline [rad].
struct OffPlaneStats {
  double share = 0.0;              ///< \brief as offPlaneShare [fraction]
  bool one_terrain_plane = false;  ///< \brief the standing-off points are one drivable plane
  double rms = 0.0;                ///< \brief their rms distance from their least-squares plane [m]
  double inclination = 0.0;        ///< \brief that plane's inclination [rad]
};
/// \brief offPlaneShare plus the plane test of the standing-off points (needs at least 30 of them).
OffPlaneStats offPlaneStats(const VotePoints& pts, const HoughPlane& plane, double sensor_height,
                            const ObstacleCheck& check, double max_incline);

/// \brief The obstacle check's verdict: if result's class is not obstacle,
/// result.off_plane_is_terrain is false and result.off_plane_share exceeds max_share [fraction],
/// the class becomes obstacle, not passable, obstacle_by_check. Returns whether it fired.
bool applyObstacleCheck(TerrainClassification& result, double max_share);

/// \brief The plane at the centre of a bin.
HoughPlane binPlane(const PlaneHoughSpace& space, const HoughBin& bin);

}  // namespace pcl_terrain
