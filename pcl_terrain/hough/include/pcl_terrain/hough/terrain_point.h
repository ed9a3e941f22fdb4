#pragma once
/// \file terrain_point.h
/// \brief The per-point terrain descriptor of TerrainFeatureEstimation, registered as a PCL point
/// type.

#include <pcl/pcl_macros.h>
#include <pcl/point_types.h>
#include <pcl/register_point_struct.h>

#include <cstdint>

namespace pcl_terrain {

/// \brief The local terrain at one point: the plane of its neighbourhood by a local Hough vote and
/// what that plane means for driving.
struct EIGEN_ALIGN16 TerrainPoint {
  /// \brief normal_x, normal_y, normal_z: unit normal of the local plane (input frame), pointing up
  PCL_ADD_NORMAL4D;
  /// \brief rms distance of the neighbours from the local plane [m]; NaN if unknown
  float roughness;
  /// \brief angle between the local plane and the robot's floor [rad]; NaN if unknown
  float inclination;
  float height;  ///< \brief the point's height above the robot's floor (robot frame z) [m]
  /// \brief TerrainClass as a number (0 floor ... 4 obstacle), kUnknownTerrain if unknown
  std::uint32_t terrain_class;
  PCL_MAKE_ALIGNED_OPERATOR_NEW
};

/// \brief TerrainPoint::terrain_class of a point with too few neighbours to say.
constexpr std::uint32_t kUnknownTerrain = 255;

}  // namespace pcl_terrain

POINT_CLOUD_REGISTER_POINT_STRUCT(
    pcl_terrain::TerrainPoint,
    (float, normal_x, normal_x)(float, normal_y, normal_y)(float, normal_z,
                                                           normal_z)(float, roughness, roughness)(
        float, inclination, inclination)(float, height, height)(std::uint32_t, terrain_class,
                                                                terrain_class))
