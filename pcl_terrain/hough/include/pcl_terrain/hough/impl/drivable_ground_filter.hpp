#pragma once

#include <pcl_terrain/hough/drivable_ground_filter.h>
#include <pcl_terrain/hough/impl/hough_plane_classifier.hpp>

#include <pcl/common/point_tests.h>

#include <algorithm>
#include <stdexcept>

namespace pcl_terrain {

template <typename PointT>
DrivableGroundFilter<PointT>::DrivableGroundFilter(bool extract_removed_indices)
    : pcl::FilterIndices<PointT>(extract_removed_indices) {
  filter_name_ = "DrivableGroundFilter";
}

template <typename PointT>
void DrivableGroundFilter<PointT>::setDistanceThreshold(double distance) {
  if (!std::isfinite(distance) || distance < 0.0)
    throw std::invalid_argument("distance threshold must be a finite value >= 0 m");
  distance_threshold_ = distance;
}

template <typename PointT>
void DrivableGroundFilter<PointT>::applyFilter(pcl::Indices& indices) {
  indices.clear();
  if (removed_indices_) removed_indices_->clear();
  classifier_.setInputCloud(input_);
  // No indices given: let the classifier take the whole cloud (its fast path, and the valid-pixel
  // test).
  classifier_.setIndices(this->fake_indices_ ? pcl::IndicesPtr() : indices_);
  pcl::Indices on_plane;
  if (classifier_.classify(classification_) && classification_.passable)
    classifier_.planeInliers(classification_, distance_threshold_, on_plane);
  warnIfMountLooksMissing();
  // on_plane is a subsequence of indices_ in its order: split indices_ into kept and removed in one
  // pass. A non-finite point is removed in both modes, as PCL's PassThrough does (a plane inlier is
  // always finite, so only the negative mode needs the test).
  std::size_t j = 0;
  for (const auto index : *indices_) {
    const bool on = j < on_plane.size() && on_plane[j] == index;
    if (on) ++j;
    if (on ? !negative_ : negative_ && pcl::isXYZFinite((*input_)[index])) {
      indices.push_back(index);
    } else if (extract_removed_indices_) {
      removed_indices_->push_back(index);
    }
  }
}

template <typename PointT>
void DrivableGroundFilter<PointT>::warnIfMountLooksMissing() {
  if (mount_given_ || warned_ || classification_.status != Status::Ok) return;
  // A level sensor's own floor leaves most points in the floor bin. With none there and one clearly
  // inclined plane holding most of the points, the usual cause is a tilted sensor nobody described.
  const TerrainClassification& r = classification_;
  const bool dominant = r.points > 0 && r.max_hits * 2 > r.points;
  if (r.floor_hits * 10 < r.points && dominant && r.inclination > deg2rad(10.0)) {
    PCL_WARN(
        "[pcl_terrain::%s::filter] No sensor mount was set and the dominant plane is inclined %.1f "
        "deg: if the "
        "sensor is tilted, call setSensorMount() (height, pitch, roll); the cloud is classified as "
        "seen by a "
        "level sensor %.2f m above the floor.\n",
        filter_name_.c_str(), rad2deg(r.inclination), classifier_.getSensorMount().sensorHeight());
    warned_ = true;
  }
}

}  // namespace pcl_terrain
