// Explicit instantiation of HoughSampleConsensus for the toolkit's point types.
#include <pcl_terrain/common/point_types.h>
#include <pcl_terrain/hough/hough_sample_consensus.h>
#include <pcl_terrain/hough/impl/hough_sample_consensus.hpp>

// PCL's own template bodies, compiled here: Debian links PCL with BIND_NOW, so a tool that loaded
// libpcl_filters, _sample_consensus and _search for these few members resolved their 46,000
// relocations before main (~25 ms of a 33 ms --version; docs/PERFORMANCE.md, start-up).
#include <pcl/sample_consensus/impl/sac_model_parallel_plane.hpp>
#include <pcl/sample_consensus/impl/sac_model_perpendicular_plane.hpp>
#include <pcl/sample_consensus/impl/sac_model_plane.hpp>
#include <pcl/impl/instantiate.hpp>

#define PCL_INSTANTIATE_HoughSampleConsensus(T) template class pcl_terrain::HoughSampleConsensus<T>;
PCL_INSTANTIATE(HoughSampleConsensus, PCL_TERRAIN_POINT_TYPES)
