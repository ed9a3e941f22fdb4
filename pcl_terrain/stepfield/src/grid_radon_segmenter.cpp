#include <pcl_terrain/common/point_types.h>
#include <pcl_terrain/stepfield/grid_radon_segmenter.h>
#include <pcl_terrain/stepfield/impl/grid_radon_segmenter.hpp>

#include <pcl/impl/instantiate.hpp>

#define PCL_INSTANTIATE_PclTerrainGridRadonSegmenter(T) \
  template class pcl_terrain::GridRadonSegmenter<T>;
PCL_INSTANTIATE(PclTerrainGridRadonSegmenter, PCL_TERRAIN_POINT_TYPES)
