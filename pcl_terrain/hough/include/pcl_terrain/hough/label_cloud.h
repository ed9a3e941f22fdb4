#pragma once
/// \file label_cloud.h
/// \brief The per-point label cloud of the tools' --labels: the input's points, order, width and
/// height, label 1 at the given indices and 0 elsewhere.

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

namespace pcl_terrain {

/// \brief A pcl::PointXYZL copy of cloud (points, width, height, header, sensor pose) with label 1
/// at indices and 0 elsewhere; indices outside the cloud are ignored.
template <typename PointT>
pcl::PointCloud<pcl::PointXYZL> labelCloud(const pcl::PointCloud<PointT>& cloud,
                                           const pcl::Indices& indices) {
  pcl::PointCloud<pcl::PointXYZL> labels;
  labels.resize(cloud.size());
  labels.width = cloud.width;
  labels.height = cloud.height;
  labels.is_dense = cloud.is_dense;
  labels.header = cloud.header;
  labels.sensor_origin_ = cloud.sensor_origin_;
  labels.sensor_orientation_ = cloud.sensor_orientation_;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    labels[i].x = cloud[i].x;
    labels[i].y = cloud[i].y;
    labels[i].z = cloud[i].z;
    labels[i].label = 0;
  }
  for (const auto i : indices)
    if (i >= 0 && static_cast<std::size_t>(i) < labels.size()) labels[i].label = 1;
  return labels;
}

}  // namespace pcl_terrain
