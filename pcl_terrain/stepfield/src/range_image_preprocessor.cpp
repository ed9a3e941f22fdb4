#include <pcl_terrain/common/point_types.h>
#include <pcl_terrain/stepfield/range_image_preprocessor.h>
#include <pcl_terrain/stepfield/impl/range_image_preprocessor.hpp>

#include <pcl/impl/instantiate.hpp>

#define PCL_INSTANTIATE_PclTerrainRangeImagePreprocessor(T) template class pcl_terrain::RangeImagePreprocessor<T>;
PCL_INSTANTIATE(PclTerrainRangeImagePreprocessor, PCL_TERRAIN_POINT_TYPES)
