// Explicit instantiation of HoughTerrainPipeline for the toolkit's point types, and its settings
// check.
#include <pcl_terrain/common/point_types.h>
#include <pcl_terrain/hough/hough_terrain_pipeline.h>
#include <pcl_terrain/hough/impl/hough_terrain_pipeline.hpp>

// PCL's own template bodies, compiled here: Debian links PCL with BIND_NOW, so a tool that loaded
// libpcl_filters, _sample_consensus and _search for these few members resolved their 46,000
// relocations before main (~25 ms of a 33 ms --version; docs/PERFORMANCE.md, start-up).
#include <pcl/filters/impl/filter_indices.hpp>
#include <pcl/impl/instantiate.hpp>

#include <cmath>
#include <stdexcept>

namespace pcl_terrain {

void HoughTerrainSettings::validate() const {
  classifier.validate();
  if (region) region->validate();
  if (!std::isfinite(inlier_distance) || inlier_distance < 0.0)
    throw std::invalid_argument("inlier distance must be a finite value >= 0 m");
}

}  // namespace pcl_terrain

#define PCL_INSTANTIATE_HoughTerrainPipeline(T) template class pcl_terrain::HoughTerrainPipeline<T>;
PCL_INSTANTIATE(HoughTerrainPipeline, PCL_TERRAIN_POINT_TYPES)
