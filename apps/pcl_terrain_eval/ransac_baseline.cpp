// pcl_terrain_eval's baselines plugin (libpcl_terrain_eval_baselines.so): PCL's own RANSAC plane,
// exactly as a PCL user would call it.
#include "ransac_baseline.h"

#include <pcl/ModelCoefficients.h>
#include <pcl/PointIndices.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/segmentation/sac_segmentation.h>

extern "C" void pcl_terrain_eval_ransac_plane(
    const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& points, double distance, int iterations,
    pcl_terrain::apps::RansacPlaneFit& fit) {
  pcl::SACSegmentation<pcl::PointXYZ> seg;
  seg.setOptimizeCoefficients(true);
  seg.setModelType(pcl::SACMODEL_PLANE);
  seg.setMethodType(pcl::SAC_RANSAC);
  seg.setDistanceThreshold(distance);
  seg.setMaxIterations(iterations);
  seg.setInputCloud(points);
  pcl::PointIndices inliers;
  pcl::ModelCoefficients coefficients;
  seg.segment(inliers, coefficients);
  fit.coefficients = coefficients.values;
  fit.inliers = inliers.indices.size();
}
