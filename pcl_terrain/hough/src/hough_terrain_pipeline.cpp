// Explicit instantiation of HoughTerrainPipeline for the toolkit's point types, and its settings
// check.
#include <pcl_terrain/common/point_types.h>
#include <pcl_terrain/hough/hough_terrain_pipeline.h>
#include <pcl_terrain/hough/impl/hough_terrain_pipeline.hpp>

// PCL's bodies of the members used here, compiled in rather than loaded with libpcl_filters,
// _sample_consensus or _search at start-up (docs/ARCHITECTURE.md, "A tool loads only what every run
// needs").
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
