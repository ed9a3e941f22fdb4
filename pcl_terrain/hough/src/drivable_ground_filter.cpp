// Explicit instantiation of DrivableGroundFilter for the toolkit's point types.
#include <pcl_terrain/common/point_types.h>
#include <pcl_terrain/hough/drivable_ground_filter.h>
#include <pcl_terrain/hough/impl/drivable_ground_filter.hpp>

// PCL's bodies of the members used here, compiled in rather than loaded with libpcl_filters,
// _sample_consensus or _search at start-up (docs/ARCHITECTURE.md, "A tool loads only what every run
// needs").
#include <pcl/filters/impl/filter_indices.hpp>
#include <pcl/impl/instantiate.hpp>

#define PCL_INSTANTIATE_DrivableGroundFilter(T) template class pcl_terrain::DrivableGroundFilter<T>;
PCL_INSTANTIATE(DrivableGroundFilter, PCL_TERRAIN_POINT_TYPES)
