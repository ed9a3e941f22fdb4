// Explicit instantiation of HoughGroundSegmentation for the toolkit's point types.
#include <pcl_terrain/common/point_types.h>
#include <pcl_terrain/ground/hough_ground_segmentation.h>
#include <pcl_terrain/ground/impl/hough_ground_segmentation.hpp>

#include <pcl/impl/instantiate.hpp>

#define PCL_INSTANTIATE_HoughGroundSegmentation(T) \
  template class pcl_terrain::HoughGroundSegmentation<T>;
PCL_INSTANTIATE(HoughGroundSegmentation, PCL_TERRAIN_POINT_TYPES)
