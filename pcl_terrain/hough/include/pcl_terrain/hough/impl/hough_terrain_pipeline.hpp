#pragma once

#include <pcl_terrain/hough/hough_terrain_pipeline.h>
#include <pcl_terrain/hough/impl/drivable_ground_filter.hpp>

namespace pcl_terrain {

template <typename PointT>
HoughTerrainPipeline<PointT>::HoughTerrainPipeline(const HoughTerrainSettings& settings) : settings_(settings) {
  settings_.validate();
  filter_.setClassifierParameters(settings_.classifier);
  filter_.setInputFrame(settings_.input_frame);
  filter_.setRegionOfInterest(settings_.region);
  filter_.setDistanceThreshold(settings_.inlier_distance);
  filter_.setVoteKernel(settings_.kernel);
}

template <typename PointT>
HoughTerrainResult HoughTerrainPipeline<PointT>::process(const typename PointCloud::ConstPtr& cloud) {
  HoughTerrainResult result;
  if (!cloud) {
    result.classification.error = "no input cloud";
    return result;
  }
  filter_.setInputCloud(cloud);
  filter_.filter(result.drivable);
  result.classification = filter_.getClassification();
  result.classification.space.reset();  // callers that want the accumulator use the classifier itself
  return result;
}

template <typename PointT>
pcl::PointCloud<pcl::PointXYZL> HoughTerrainPipeline<PointT>::labelCloud(const PointCloud& cloud,
                                                                        const pcl::Indices& drivable) {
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
  for (const auto i : drivable) labels[i].label = 1;
  return labels;
}

}  // namespace pcl_terrain
