#pragma once
/// \file point_types.h
/// \brief The point types every template in pcl_terrain is explicitly instantiated for.

#include <pcl/point_types.h>

/// \brief Sequence for PCL_INSTANTIATE: the short list of point types with x, y, z that ship
/// compiled. Other point types work by defining PCL_NO_PRECOMPILE before including a header, as in
/// PCL.
#define PCL_TERRAIN_POINT_TYPES                                                         \
  (pcl::PointXYZ)(pcl::PointXYZI)(pcl::PointXYZL)(pcl::PointXYZRGB)(pcl::PointXYZRGBA)( \
      pcl::PointNormal)(pcl::PointXYZRGBNormal)(pcl::PointXYZINormal)(pcl::PointXYZLNormal)
