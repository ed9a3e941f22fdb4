#pragma once

#include <pcl_terrain/common/angles.h>
#include <pcl_terrain/hough/hough_sample_consensus.h>

#include <pcl/console/print.h>
#include <pcl/sample_consensus/sac_model_parallel_plane.h>
#include <pcl/sample_consensus/sac_model_perpendicular_plane.h>

#include <cmath>
#include <optional>
#include <stdexcept>

namespace pcl_terrain {

template <typename PointT>
void HoughSampleConsensus<PointT>::setAngularResolution(double resolution) {
  if (!std::isfinite(resolution) || resolution <= 0.0 || resolution > deg2rad(30.0))
    throw std::invalid_argument(
        "HoughSampleConsensus: the angular resolution must be in (0, 30] deg");
  angular_resolution_ = resolution;
}

template <typename PointT>
bool HoughSampleConsensus<PointT>::computeModel(int /*debug_verbosity_level*/) {
  model_.clear();
  inliers_.clear();
  model_coefficients_.resize(0);
  iterations_ = 0;
  if (!sac_model_ || !sac_model_->getInputCloud()) {
    PCL_ERROR("[pcl_terrain::HoughSampleConsensus::computeModel] No model or no input cloud.\n");
    return false;
  }
  if (!std::isfinite(threshold_) || threshold_ <= 0.0) {
    PCL_ERROR(
        "[pcl_terrain::HoughSampleConsensus::computeModel] The distance threshold must be finite "
        "and > 0.\n");
    return false;
  }
  std::optional<PlaneSearch> search;
  switch (sac_model_->getModelType()) {
    case pcl::SACMODEL_PLANE:
    case pcl::SACMODEL_NORMAL_PLANE:
    case pcl::SACMODEL_NORMAL_PARALLEL_PLANE:
      search = PlaneSearch::anyOrientation();
      break;
    case pcl::SACMODEL_PERPENDICULAR_PLANE: {
      const auto m = std::dynamic_pointer_cast<pcl::SampleConsensusModelPerpendicularPlane<PointT>>(
          sac_model_);
      if (m && m->getAxis().norm() > 0.0f && m->getEpsAngle() > 0.0)
        search = PlaneSearch::normalNear(m->getAxis(), m->getEpsAngle());
      break;
    }
    case pcl::SACMODEL_PARALLEL_PLANE: {
      const auto m =
          std::dynamic_pointer_cast<pcl::SampleConsensusModelParallelPlane<PointT>>(sac_model_);
      if (m && m->getAxis().norm() > 0.0f && m->getEpsAngle() > 0.0)
        search = PlaneSearch::parallelTo(m->getAxis(), m->getEpsAngle());
      break;
    }
    default:
      break;
  }
  if (!search) {
    PCL_ERROR(
        "[pcl_terrain::HoughSampleConsensus::computeModel] Model type %d is not a plane model it "
        "serves (or "
        "its axis / eps angle is unset).\n",
        static_cast<int>(sac_model_->getModelType()));
    return false;
  }
  search->angular_resolution = std::min(search->angular_resolution, angular_resolution_);

  const auto& cloud = *sac_model_->getInputCloud();
  const pcl::IndicesPtr& indices = sac_model_->getIndices();
  const std::size_t n = indices ? indices->size() : cloud.size();
  std::vector<float> x(n), y(n), z(n);
  for (std::size_t k = 0; k < n; ++k) {
    const PointT& p = cloud[indices ? (*indices)[k] : static_cast<pcl::index_t>(k)];
    x[k] = p.x;
    y[k] = p.y;
    z[k] = p.z;
  }
  const DominantPlane plane =
      findDominantPlane(x.data(), y.data(), z.data(), n, *search, threshold_);
  iterations_ = 1;
  if (!plane.found) {
    PCL_ERROR("[pcl_terrain::HoughSampleConsensus::computeModel] No plane with 3 inliers found.\n");
    return false;
  }
  model_coefficients_.resize(4);
  model_coefficients_ << static_cast<float>(plane.normal.x()), static_cast<float>(plane.normal.y()),
      static_cast<float>(plane.normal.z()), static_cast<float>(plane.offset);
  // The model's own inlier definition (normal weights, the eps check), so inliers mean what
  // RANSAC's do.
  sac_model_->selectWithinDistance(model_coefficients_, threshold_, inliers_);
  if (inliers_.size() < 3) {
    PCL_ERROR(
        "[pcl_terrain::HoughSampleConsensus::computeModel] The plane has fewer than 3 inliers "
        "under the model.\n");
    model_coefficients_.resize(0);
    inliers_.clear();
    return false;
  }
  // model_: three spread inliers (the first, the farthest from it, the farthest from their line),
  // standing in for RANSAC's sample.
  const auto at = [&](pcl::index_t i) { return cloud[i].getVector3fMap(); };
  const pcl::index_t a = inliers_.front();
  pcl::index_t b = a, c = a;
  float best = -1.0f;
  for (const auto i : inliers_)
    if ((at(i) - at(a)).squaredNorm() > best) best = (at(i) - at(a)).squaredNorm(), b = i;
  best = -1.0f;
  for (const auto i : inliers_)
    if ((at(i) - at(a)).cross(at(b) - at(a)).squaredNorm() > best)
      best = (at(i) - at(a)).cross(at(b) - at(a)).squaredNorm(), c = i;
  model_ = {a, b, c};
  return true;
}

}  // namespace pcl_terrain
