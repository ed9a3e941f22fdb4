#pragma once

#include <pcl_terrain/hough/hough_decision.h>
#include <pcl_terrain/hough/hough_plane_segmentation.h>
#include <pcl_terrain/hough/impl/hough_plane_classifier.hpp>

namespace pcl_terrain {

template <typename PointT>
void HoughPlaneSegmentation<PointT>::segment(pcl::PointIndices& inliers,
                                             pcl::ModelCoefficients& model_coefficients) {
  inliers.indices.clear();
  model_coefficients.values.clear();
  if (!initCompute()) {
    PCL_ERROR("[pcl_terrain::HoughPlaneSegmentation::segment] No input cloud given.\n");
    return;
  }
  inliers.header = model_coefficients.header = input_->header;
  classifier_.setInputCloud(input_);
  classifier_.setIndices(this->fake_indices_ ? pcl::IndicesPtr() : indices_);
  if (!classifier_.classify(classification_) || !classification_.max_bin.valid()) {
    deinitCompute();
    return;
  }
  // The dominant plane is bin_max whatever the class: the floor rule of Algorithm 3 is a
  // drivability decision, not a plane search, so refine again if it picked the floor bin instead.
  TerrainClassification dominant = classification_;
  if (!(classification_.max_bin == classification_.floor_bin) ||
      classification_.terrain_class != TerrainClass::Floor) {
    LevelledPoints pts;
    classifier_.levelPoints(pts);
    double mean_z = 0.0;
    dominant.plane = refinePlane(*classification_.space, classification_.max_bin, pts.view(),
                                 0.5 * classifier_.getParameters().space.d_resolution,
                                 dominant.plane_inliers, mean_z);
  }
  classifier_.planeInliers(dominant, threshold_, inliers.indices);
  // n . (A p + b) = d in the Hough frame is (A^T n) . p - (d - n . b) = 0 in the input frame.
  const Eigen::Affine3f& A = classifier_.getVotingTransform();
  const Eigen::Vector3f n_hough = dominant.plane.normal().cast<float>();
  const Eigen::Vector3f n = A.linear().transpose() * n_hough;
  const float d = static_cast<float>(dominant.plane.d) - n_hough.dot(A.translation());
  model_coefficients.values = {n.x(), n.y(), n.z(), -d};
  deinitCompute();
}

}  // namespace pcl_terrain
