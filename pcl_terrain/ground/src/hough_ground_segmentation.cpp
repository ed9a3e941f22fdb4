// Explicit instantiation of HoughGroundSegmentation for the toolkit's point types.
#include <pcl_terrain/common/point_types.h>
#include <pcl_terrain/ground/hough_ground_segmentation.h>
#include <pcl_terrain/ground/impl/hough_ground_segmentation.hpp>

// PCL's own template bodies, compiled here: Debian links PCL with BIND_NOW, so a tool that loaded
// libpcl_filters, _sample_consensus and _search for these few members resolved their 46,000
// relocations before main (~25 ms of a 33 ms --version; docs/PERFORMANCE.md, start-up).
#include <pcl/filters/impl/filter_indices.hpp>
#include <pcl/impl/instantiate.hpp>

#define PCL_INSTANTIATE_HoughGroundSegmentation(T) \
  template class pcl_terrain::HoughGroundSegmentation<T>;
PCL_INSTANTIATE(HoughGroundSegmentation, PCL_TERRAIN_POINT_TYPES)
