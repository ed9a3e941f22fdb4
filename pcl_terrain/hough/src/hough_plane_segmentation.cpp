// Explicit instantiation of HoughPlaneSegmentation for the toolkit's point types.
#include <pcl_terrain/common/point_types.h>
#include <pcl_terrain/hough/hough_plane_segmentation.h>
#include <pcl_terrain/hough/impl/hough_plane_segmentation.hpp>

// PCL's own template bodies, compiled here: Debian links PCL with BIND_NOW, so a tool that loaded
// libpcl_filters, _sample_consensus and _search for these few members resolved their 46,000
// relocations before main (~25 ms of a 33 ms --version; docs/PERFORMANCE.md, start-up).
#include <pcl/sample_consensus/impl/sac_model_parallel_plane.hpp>
#include <pcl/sample_consensus/impl/sac_model_perpendicular_plane.hpp>
#include <pcl/sample_consensus/impl/sac_model_plane.hpp>
#include <pcl/impl/instantiate.hpp>

#define PCL_INSTANTIATE_HoughPlaneSegmentation(T) \
  template class pcl_terrain::HoughPlaneSegmentation<T>;
PCL_INSTANTIATE(HoughPlaneSegmentation, PCL_TERRAIN_POINT_TYPES)
