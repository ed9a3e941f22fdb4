// Explicit instantiation of HoughPlaneSegmentation for the toolkit's point types.
#include <pcl_terrain/common/point_types.h>
#include <pcl_terrain/hough/hough_plane_segmentation.h>
#include <pcl_terrain/hough/impl/hough_plane_segmentation.hpp>

#include <pcl/impl/instantiate.hpp>

#define PCL_INSTANTIATE_HoughPlaneSegmentation(T) \
  template class pcl_terrain::HoughPlaneSegmentation<T>;
PCL_INSTANTIATE(HoughPlaneSegmentation, PCL_TERRAIN_POINT_TYPES)
