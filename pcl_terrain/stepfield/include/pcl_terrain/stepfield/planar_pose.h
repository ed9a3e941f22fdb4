#pragma once
/// \file planar_pose.h
/// \brief A rigid motion in the ground plane (x, y, yaw), for robot poses and motions between
/// frames.

#include <Eigen/Core>

namespace pcl_terrain {

/// \brief Pose of a frame B in a frame A: a point p_B maps to p_A = R(yaw) p_B + (x, y).
///
/// Used for the robot pose in the map (B = current robot frame, A = map frame) and for the motion
/// between two frames (B = new robot frame, A = previous robot frame; x forward, y left).
struct PlanarPose {
  double x = 0.0;    ///< \brief translation along A's x [m]
  double y = 0.0;    ///< \brief translation along A's y [m]
  double yaw = 0.0;  ///< \brief rotation of B's x axis from A's x [rad], in (-pi, pi]

  /// \brief p (in B) expressed in A [m].
  Eigen::Vector2d apply(const Eigen::Vector2d& p) const;
  /// \brief The pose of A in B.
  PlanarPose inverse() const;
  /// \brief This pose followed by `next` (next given in B): the pose of next's frame in A.
  PlanarPose compose(const PlanarPose& next) const;
  /// \brief Length of the translation [m].
  double distance() const;
};

/// \brief Wrap an angle into (-pi, pi] [rad].
double wrapAngle(double a);

}  // namespace pcl_terrain
