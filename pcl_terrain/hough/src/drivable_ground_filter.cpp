// Explicit instantiation of DrivableGroundFilter for the toolkit's point types.
#include <pcl_terrain/common/point_types.h>
#include <pcl_terrain/hough/drivable_ground_filter.h>
#include <pcl_terrain/hough/impl/drivable_ground_filter.hpp>

#include <pcl/impl/instantiate.hpp>

#define PCL_INSTANTIATE_DrivableGroundFilter(T) template class pcl_terrain::DrivableGroundFilter<T>;
PCL_INSTANTIATE(DrivableGroundFilter, PCL_TERRAIN_POINT_TYPES)
