// Explicit instantiation of HoughGroundSegmentation for the toolkit's point types.
#include <pcl_terrain/common/point_types.h>
#include <pcl_terrain/ground/hough_ground_segmentation.h>
#include <pcl_terrain/ground/impl/hough_ground_segmentation.hpp>

// PCL's bodies of the members used here, compiled in rather than loaded with libpcl_filters,
// _sample_consensus or _search at start-up (docs/ARCHITECTURE.md, "A tool loads only what every run
// needs").
#include <pcl/filters/impl/filter_indices.hpp>
#include <pcl/impl/instantiate.hpp>

#define PCL_INSTANTIATE_HoughGroundSegmentation(T) \
  template class pcl_terrain::HoughGroundSegmentation<T>;
PCL_INSTANTIATE(HoughGroundSegmentation, PCL_TERRAIN_POINT_TYPES)
