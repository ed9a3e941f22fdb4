#pragma once
/// \file map_block_point.h
/// \brief One block of a BlockTerrainMap as a PCL point (the --map PCD of pcl_terrain_map).

#include <pcl/pcl_macros.h>
#include <pcl/point_types.h>
#include <pcl/register_point_struct.h>

#include <cstdint>

namespace pcl_terrain {

/// \brief x, y: the block's centre in the map frame (the first frame's robot frame) [m]; z: its
/// height above the floor [m], so the cloud shows the map in any PCD viewer.
struct EIGEN_ALIGN16 MapBlockPoint {
  PCL_ADD_POINT4D;   ///< \brief x, y centre, z = height [m]
  float height;      ///< \brief the map's height estimate [m]
  float level;       ///< \brief the nearest height level [m]
  float confidence;  ///< \brief agreeing / observations * min(1, observations / 3), in [0, 1]
  std::uint32_t observations;  ///< \brief frames that saw the block [count]
  std::uint32_t last_seen;     ///< \brief index of the last frame that saw it
  PCL_MAKE_ALIGNED_OPERATOR_NEW
};

}  // namespace pcl_terrain

POINT_CLOUD_REGISTER_POINT_STRUCT(
    pcl_terrain::MapBlockPoint,
    (float, x, x)(float, y, y)(float, z, z)(float, height, height)(float, level, level)(
        float, confidence, confidence)(std::uint32_t, observations,
                                       observations)(std::uint32_t, last_seen, last_seen))
