#pragma once

#include <pcl_terrain/hough/hough_terrain_pipeline.h>
#include <pcl_terrain/hough/impl/drivable_ground_filter.hpp>
#include <pcl_terrain/hough/label_cloud.h>

namespace pcl_terrain {

template <typename PointT>
HoughTerrainPipeline<PointT>::HoughTerrainPipeline(const HoughTerrainSettings& settings)
    : settings_(settings) {
  settings_.validate();
  filter_.setClassifierParameters(settings_.classifier);
  filter_.setInputFrame(settings_.input_frame);
  filter_.setRegionOfInterest(settings_.region);
  filter_.setDistanceThreshold(settings_.inlier_distance);
  filter_.setVoteKernel(settings_.kernel);
}

template <typename PointT>
HoughTerrainResult HoughTerrainPipeline<PointT>::process(
    const typename PointCloud::ConstPtr& cloud) {
  HoughTerrainResult result;
  if (!cloud) {
    result.classification.error = "no input cloud";
    return result;
  }
  filter_.setInputCloud(cloud);
  filter_.filter(result.drivable);
  result.classification = filter_.getClassification();
  result.classification.space
      .reset();  // callers that want the accumulator use the classifier itself
  return result;
}

template <typename PointT>
pcl::PointCloud<pcl::PointXYZL> HoughTerrainPipeline<PointT>::labelCloud(
    const PointCloud& cloud, const pcl::Indices& drivable) {
  return pcl_terrain::labelCloud(cloud, drivable);
}

}  // namespace pcl_terrain
