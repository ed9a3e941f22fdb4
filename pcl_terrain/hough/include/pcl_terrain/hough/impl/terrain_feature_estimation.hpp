#pragma once

#include <pcl_terrain/common/angles.h>
#include <pcl_terrain/hough/dominant_plane.h>
#include <pcl_terrain/hough/terrain_feature_estimation.h>

#include <pcl/features/impl/feature.hpp>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace pcl_terrain {

template <typename PointInT, typename PointOutT>
void TerrainFeatureEstimation<PointInT, PointOutT>::setSettings(
    const TerrainFeatureSettings& settings) {
  settings.validate();
  settings_ = settings;
}

template <typename PointInT, typename PointOutT>
void TerrainFeatureEstimation<PointInT, PointOutT>::setSensorMount(const SensorMount& mount) {
  TerrainFeatureSettings s = settings_;
  s.mount = mount;
  setSettings(s);
}

template <typename PointInT, typename PointOutT>
void TerrainFeatureEstimation<PointInT, PointOutT>::computeFeature(PointCloudOut& output) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const Eigen::Isometry3d robot_from_sensor = settings_.mount.robotFromSensor();
  // The robot's up in the input frame, which the inclination is measured from. The local planes are
  // searched in every orientation: a wall's neighbourhood must come out as the wall, steep.
  const Eigen::Vector3d up = robot_from_sensor.linear().transpose() * Eigen::Vector3d::UnitZ();
  PlaneSearch search = PlaneSearch::anyOrientation();
  search.angular_resolution = settings_.angular_resolution;
  search.max_distance_bins = 16;
  pcl::Indices neighbours;
  std::vector<float> distances, x, y, z;
  output.is_dense = true;
  for (std::size_t i = 0; i < this->indices_->size(); ++i) {
    PointOutT& out = output[i];
    const PointInT& p = (*this->input_)[(*this->indices_)[i]];
    out.normal_x = out.normal_y = out.normal_z = out.roughness = out.inclination = nan;
    out.terrain_class = kUnknownTerrain;
    const Eigen::Vector3d robot_p = robot_from_sensor * Eigen::Vector3d(p.x, p.y, p.z);
    out.height = static_cast<float>(robot_p.z());
    const bool searched =
        std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z) &&
        this->searchForNeighbors((*this->indices_)[i], this->search_parameter_, neighbours,
                                 distances) >= static_cast<int>(settings_.min_neighbours);
    DominantPlane plane;
    if (searched) {
      x.resize(neighbours.size());
      y.resize(neighbours.size());
      z.resize(neighbours.size());
      for (std::size_t k = 0; k < neighbours.size(); ++k) {
        const PointInT& q = (*this->surface_)[neighbours[k]];
        x[k] = q.x;
        y[k] = q.y;
        z[k] = q.z;
      }
      plane = findDominantPlane(x.data(), y.data(), z.data(), x.size(), search,
                                settings_.plane_threshold);
    }
    if (!plane.found || plane.inliers.size() < settings_.min_neighbours) {
      output.is_dense = false;
      continue;
    }
    double sq = 0.0;
    for (std::size_t k = 0; k < x.size(); ++k) {
      const double r = plane.normal.dot(Eigen::Vector3d(x[k], y[k], z[k])) + plane.offset;
      sq += r * r;
    }
    const double roughness = std::sqrt(sq / static_cast<double>(x.size()));
    const Eigen::Vector3d normal =
        plane.normal.dot(up) < 0 ? Eigen::Vector3d(-plane.normal) : plane.normal;
    const double inclination = std::acos(std::clamp(normal.dot(up), -1.0, 1.0));
    out.normal_x = static_cast<float>(normal.x());
    out.normal_y = static_cast<float>(normal.y());
    out.normal_z = static_cast<float>(normal.z());
    out.roughness = static_cast<float>(roughness);
    out.inclination = static_cast<float>(inclination);
    TerrainClass c = TerrainClass::Floor;
    if (inclination > settings_.max_incline || roughness > settings_.max_roughness)
      c = TerrainClass::Obstacle;
    else if (inclination >= settings_.ramp_min_incline)
      c = TerrainClass::Ramp;
    else if (robot_p.z() > settings_.max_step)
      c = TerrainClass::Plateau;
    else if (robot_p.z() < -settings_.max_step)
      c = TerrainClass::Canyon;
    out.terrain_class = static_cast<std::uint32_t>(c);
  }
}

}  // namespace pcl_terrain
