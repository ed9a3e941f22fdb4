// Explicit instantiation of HoughPlaneSegmentation for the toolkit's point types.
#include <pcl_terrain/common/point_types.h>
#include <pcl_terrain/hough/hough_plane_segmentation.h>
#include <pcl_terrain/hough/impl/hough_plane_segmentation.hpp>

// PCL's bodies of the members used here, compiled in rather than loaded with libpcl_filters,
// _sample_consensus or _search at start-up (docs/ARCHITECTURE.md, "A tool loads only what every run
// needs").
#include <pcl/sample_consensus/impl/sac_model_parallel_plane.hpp>
#include <pcl/sample_consensus/impl/sac_model_perpendicular_plane.hpp>
#include <pcl/sample_consensus/impl/sac_model_plane.hpp>
#include <pcl/impl/instantiate.hpp>

#define PCL_INSTANTIATE_HoughPlaneSegmentation(T) \
  template class pcl_terrain::HoughPlaneSegmentation<T>;
PCL_INSTANTIATE(HoughPlaneSegmentation, PCL_TERRAIN_POINT_TYPES)
