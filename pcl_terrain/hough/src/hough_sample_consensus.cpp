// Explicit instantiation of HoughSampleConsensus for the toolkit's point types.
#include <pcl_terrain/common/point_types.h>
#include <pcl_terrain/hough/hough_sample_consensus.h>
#include <pcl_terrain/hough/impl/hough_sample_consensus.hpp>

// PCL's bodies of the members used here, compiled in rather than loaded with libpcl_filters,
// _sample_consensus or _search at start-up (docs/ARCHITECTURE.md, "A tool loads only what every run
// needs").
#include <pcl/sample_consensus/impl/sac_model_parallel_plane.hpp>
#include <pcl/sample_consensus/impl/sac_model_perpendicular_plane.hpp>
#include <pcl/sample_consensus/impl/sac_model_plane.hpp>
#include <pcl/impl/instantiate.hpp>

#define PCL_INSTANTIATE_HoughSampleConsensus(T) template class pcl_terrain::HoughSampleConsensus<T>;
PCL_INSTANTIATE(HoughSampleConsensus, PCL_TERRAIN_POINT_TYPES)
