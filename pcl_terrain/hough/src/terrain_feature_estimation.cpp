// Explicit instantiation of TerrainFeatureEstimation for the toolkit's point types, and its
// settings check.
#include <pcl_terrain/common/point_types.h>
#include <pcl_terrain/hough/impl/terrain_feature_estimation.hpp>
#include <pcl_terrain/hough/terrain_feature_estimation.h>

// PCL's bodies of the members used here, compiled in rather than loaded with libpcl_filters,
// _sample_consensus or _search at start-up (docs/ARCHITECTURE.md, "A tool loads only what every run
// needs").
#include <pcl/kdtree/impl/kdtree_flann.hpp>
#include <pcl/search/impl/kdtree.hpp>
#include <pcl/search/impl/organized.hpp>
#include <pcl/search/impl/search.hpp>
#include <pcl/impl/instantiate.hpp>

#include <cmath>
#include <stdexcept>
#include <string>

namespace pcl_terrain {

void TerrainFeatureSettings::validate() const {
  auto require = [](bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument("terrain feature: " + what);
  };
  mount.validate();
  require(std::isfinite(max_step) && max_step >= 0, "max_step must be finite and >= 0 [m]");
  require(std::isfinite(max_incline) && max_incline >= 0 && max_incline <= deg2rad(90.0),
          "max_incline must be in [0, 90] deg");
  require(
      std::isfinite(ramp_min_incline) && ramp_min_incline >= 0 && ramp_min_incline <= max_incline,
      "ramp_min_incline must be in [0, max_incline]");
  require(std::isfinite(max_roughness) && max_roughness >= 0,
          "max_roughness must be finite and >= 0 [m]");
  require(std::isfinite(plane_threshold) && plane_threshold > 0,
          "plane_threshold must be finite and > 0 [m]");
  require(min_neighbours >= 3, "min_neighbours must be >= 3");
  require(std::isfinite(angular_resolution) && angular_resolution > 0 &&
              angular_resolution <= deg2rad(30.0),
          "angular_resolution must be in (0, 30] deg");
}

}  // namespace pcl_terrain

#define PCL_INSTANTIATE_TerrainFeatureEstimation(T) \
  template class pcl_terrain::TerrainFeatureEstimation<T, pcl_terrain::TerrainPoint>;
PCL_INSTANTIATE(TerrainFeatureEstimation, PCL_TERRAIN_POINT_TYPES)
