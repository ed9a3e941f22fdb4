// Explicit instantiation of HoughPlaneClassifier for the toolkit's point types.
#include <pcl_terrain/common/point_types.h>
#include <pcl_terrain/hough/hough_plane_classifier.h>
#include <pcl_terrain/hough/impl/hough_plane_classifier.hpp>

#include <pcl/impl/instantiate.hpp>

#define PCL_INSTANTIATE_HoughPlaneClassifier(T) template class pcl_terrain::HoughPlaneClassifier<T>;
PCL_INSTANTIATE(HoughPlaneClassifier, PCL_TERRAIN_POINT_TYPES)
