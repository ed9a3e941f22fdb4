#pragma once
/// \file dominant_plane.h
/// \brief The plane most points lie on, in any orientation, by Hough votes around a few "up"
/// directions and a least-squares refinement that shrinks to the distance threshold. The core of
/// HoughPlaneSegmentation and HoughSampleConsensus (pcl::SACSegmentation's and
/// pcl::SampleConsensus' interfaces) and of the local planes of TerrainFeatureEstimation.

#include <pcl_terrain/hough/vote_kernel.h>

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace pcl_terrain {

/// \brief Where to look for the plane.
///
/// Each orientation is a rotation whose rows are a local frame's axes in the input frame; the local
/// z is the "up" the Hough space's angles tilt from. Normals with |rho_x| <= max_rho_x and
/// |rho_y| <= max_rho_y around some orientation's up are found (tan rho = n_x / n_z, n_y / n_z).
struct PlaneSearch {
  std::vector<Eigen::Matrix3f> orientations{
      Eigen::Matrix3f::Identity()};  ///< \brief local frames (rows: axes)
  double max_rho_x = 1.0472;         ///< \brief |rho_x| limit around each up [rad] (default 60 deg)
  double max_rho_y = 1.0472;         ///< \brief |rho_y| limit around each up [rad]
  double angular_resolution = 0.0873;  ///< \brief angle step of the votes [rad] (default 5 deg)
  int max_distance_bins = 64;  ///< \brief distance bins over the cloud's extent (the fit refines)

  /// \brief Every plane: three ups (x, y, z) with 60 deg cones cover every direction (each is
  /// within 54.7 deg of an axis).
  static PlaneSearch anyOrientation();
  /// \brief Planes whose normal lies within eps [rad] of axis (pcl::SACMODEL_PERPENDICULAR_PLANE).
  static PlaneSearch normalNear(const Eigen::Vector3f& axis, double eps);
  /// \brief Planes parallel to axis within eps [rad]: normals within eps of the plane perpendicular
  /// to axis (pcl::SACMODEL_PARALLEL_PLANE), three ups 60 deg apart around it.
  static PlaneSearch parallelTo(const Eigen::Vector3f& axis, double eps);
  /// \brief Throws std::invalid_argument naming a value that is not finite, limits outside (0, 89]
  /// deg, a resolution <= 0, fewer than 1 orientation or a non-orthonormal one, or
  /// max_distance_bins < 1.
  void validate() const;
};

/// \brief The plane found, in the input frame.
struct DominantPlane {
  bool found = false;               ///< \brief a plane with at least 3 inliers was found
  Eigen::Vector3d normal{0, 0, 1};  ///< \brief unit normal, pointing along the chosen up
  double offset = 0.0;              ///< \brief d of n . p + d = 0 [m]
  std::size_t votes = 0;            ///< \brief hits of the winning bin [count]
  std::vector<int> inliers;  ///< \brief indices (into the arrays) within the threshold, ascending
};

/// \brief Finds the dominant plane of n points (coordinate arrays [m], non-finite points ignored).
/// \param threshold inlier distance [m] the refinement shrinks to (> 0)
/// \note The refined plane stays inside the search's cones: a least-squares fit that leaves them
///       (a constrained model) falls back to the best bin's plane.
/// \note Votes are cast relative to the points' centroid (computed in double precision), so the
///       distance axis spans the cloud, wherever it is.
DominantPlane findDominantPlane(const float* x, const float* y, const float* z, std::size_t n,
                                const PlaneSearch& search, double threshold,
                                VoteKernel kernel = VoteKernel::Auto);

}  // namespace pcl_terrain
