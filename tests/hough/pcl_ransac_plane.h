#pragma once
// PCL's own RANSAC plane, the reference the Hough planes are compared with in the tests.
#include <pcl/ModelCoefficients.h>
#include <pcl/PointIndices.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/segmentation/sac_segmentation.h>

namespace pcl_terrain::test {

/// \brief pcl::SACSegmentation with a plane model, RANSAC, 1,000 iterations and inliers within
/// distance [m] of the plane: the inliers and the plane (a, b, c, d) it returns.
inline void pclRansacPlane(const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& cloud, double distance,
                           pcl::PointIndices& inliers, pcl::ModelCoefficients& plane) {
  pcl::SACSegmentation<pcl::PointXYZ> ransac;
  ransac.setModelType(pcl::SACMODEL_PLANE);
  ransac.setMethodType(pcl::SAC_RANSAC);
  ransac.setDistanceThreshold(distance);
  ransac.setMaxIterations(1000);
  ransac.setInputCloud(cloud);
  ransac.segment(inliers, plane);
}

}  // namespace pcl_terrain::test
