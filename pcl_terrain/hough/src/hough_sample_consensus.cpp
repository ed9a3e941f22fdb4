// Explicit instantiation of HoughSampleConsensus for the toolkit's point types.
#include <pcl_terrain/common/point_types.h>
#include <pcl_terrain/hough/hough_sample_consensus.h>
#include <pcl_terrain/hough/impl/hough_sample_consensus.hpp>

#include <pcl/impl/instantiate.hpp>

#define PCL_INSTANTIATE_HoughSampleConsensus(T) template class pcl_terrain::HoughSampleConsensus<T>;
PCL_INSTANTIATE(HoughSampleConsensus, PCL_TERRAIN_POINT_TYPES)
