#pragma once
/// \file traversability_map.hpp
/// \brief TraversabilityMap::integrate for PCL clouds: copies the coordinates into arrays.

#include <pcl_terrain/ground/traversability_map.h>

namespace pcl_terrain {

template <typename PointT>
MapIntegration TraversabilityMap::integrate(const pcl::PointCloud<PointT>& cloud,
                                            const std::vector<std::uint8_t>& labels,
                                            const Eigen::Isometry3d& map_from_sensor, double time) {
  const std::size_t n = std::min(cloud.size(), labels.size());
  px_.resize(n);
  py_.resize(n);
  pz_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    px_[i] = cloud[i].x;
    py_[i] = cloud[i].y;
    pz_[i] = cloud[i].z;
  }
  return integrate(px_.data(), py_.data(), pz_.data(), labels.data(), n, map_from_sensor, time);
}

template <typename PointT>
MapIntegration TraversabilityMap::integrate(const pcl::PointCloud<PointT>& cloud,
                                            const pcl::Indices& ground,
                                            const GroundSegmentationResult& result,
                                            const Eigen::Isometry3d& map_from_sensor, double time) {
  if (result.status != Status::Ok) return {};
  pl_.assign(cloud.size(), 0);
  for (const auto k : ground)
    if (k >= 0 && static_cast<std::size_t>(k) < pl_.size())
      pl_[static_cast<std::size_t>(k)] = kGroundLabel;
  return integrate<PointT>(cloud, pl_, map_from_sensor * Eigen::Translation3d(result.origin_offset),
                           time);
}

}  // namespace pcl_terrain
