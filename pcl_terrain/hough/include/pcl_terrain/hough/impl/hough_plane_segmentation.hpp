#pragma once

#include <pcl_terrain/hough/hough_decision.h>
#include <pcl_terrain/hough/hough_plane_segmentation.h>
#include <pcl_terrain/hough/impl/hough_plane_classifier.hpp>
#include <pcl_terrain/hough/hough_sample_consensus.h>

#include <pcl/common/centroid.h>
#include <Eigen/Eigenvalues>
#include <pcl/console/print.h>
#include <pcl/sample_consensus/sac_model_parallel_plane.h>
#include <pcl/sample_consensus/sac_model_perpendicular_plane.h>
#include <pcl/sample_consensus/sac_model_plane.h>

#include <algorithm>
#include <memory>

#include <cmath>
#include <stdexcept>

namespace pcl_terrain {

template <typename PointT>
void HoughPlaneSegmentation<PointT>::setDistanceThreshold(double threshold) {
  if (!std::isfinite(threshold) || threshold <= 0.0)
    throw std::invalid_argument(
        "HoughPlaneSegmentation: the distance threshold must be a finite value > 0 m");
  threshold_ = threshold;
}

template <typename PointT>
void HoughPlaneSegmentation<PointT>::setEpsAngle(double eps) {
  if (!std::isfinite(eps) || eps < 0.0 || eps > deg2rad(89.0))
    throw std::invalid_argument(
        "HoughPlaneSegmentation: the angle tolerance must be 0 (none) or in (0, 89] deg");
  eps_angle_ = eps;
}

template <typename PointT>
void HoughPlaneSegmentation<PointT>::setNumberOfThreads(int threads) {
  if (threads < 0)
    throw std::invalid_argument("HoughPlaneSegmentation: the number of threads must be >= 0");
  threads_ = threads;
}

template <typename PointT>
void HoughPlaneSegmentation<PointT>::setSamplesMaxDist(
    const double& radius, typename pcl::search::Search<PointT>::Ptr /*search*/) {
  if (!std::isfinite(radius) || radius < 0.0)
    throw std::invalid_argument(
        "HoughPlaneSegmentation: the sample radius must be finite and >= 0 m");
  samples_radius_ = radius;
}

template <typename PointT>
void HoughPlaneSegmentation<PointT>::makeModelAndMethod() {
  model_.reset();
  method_.reset();
  const int type = ground_mode_ ? pcl::SACMODEL_PLANE : model_type_;
  if (type == pcl::SACMODEL_PLANE) {
    model_.reset(new pcl::SampleConsensusModelPlane<PointT>(input_, *indices_));
  } else if (type == pcl::SACMODEL_PERPENDICULAR_PLANE) {
    auto m =
        std::make_shared<pcl::SampleConsensusModelPerpendicularPlane<PointT>>(input_, *indices_);
    m->setAxis(axis_);
    m->setEpsAngle(eps_angle_);
    model_ = m;
  } else if (type == pcl::SACMODEL_PARALLEL_PLANE) {
    auto m = std::make_shared<pcl::SampleConsensusModelParallelPlane<PointT>>(input_, *indices_);
    m->setAxis(axis_);
    m->setEpsAngle(eps_angle_);
    model_ = m;
  } else {
    return;
  }
  auto method = std::make_shared<HoughSampleConsensus<PointT>>(model_, threshold_);
  method->setAngularResolution(std::min(angular_resolution_, deg2rad(30.0)));
  method_ = method;
}

template <typename PointT>
void HoughPlaneSegmentation<PointT>::setAngularResolution(double resolution) {
  if (!std::isfinite(resolution) || resolution <= 0.0 || resolution > deg2rad(30.0))
    throw std::invalid_argument(
        "HoughPlaneSegmentation: the angular resolution must be in (0, 30] deg");
  angular_resolution_ = resolution;
}

template <typename PointT>
void HoughPlaneSegmentation<PointT>::setParameters(const HoughClassifierSettings& parameters) {
  classifier_.setParameters(parameters);
  ground_mode_ = true;
}

template <typename PointT>
void HoughPlaneSegmentation<PointT>::setSensorMount(const SensorMount& mount) {
  classifier_.setSensorMount(mount);
  ground_mode_ = true;
}

template <typename PointT>
void HoughPlaneSegmentation<PointT>::setSensorHeight(double height) {
  classifier_.setSensorHeight(height);
  ground_mode_ = true;
}

template <typename PointT>
void HoughPlaneSegmentation<PointT>::setSensorAttitude(double pitch, double roll) {
  classifier_.setSensorAttitude(pitch, roll);
  ground_mode_ = true;
}

template <typename PointT>
std::optional<PlaneSearch> HoughPlaneSegmentation<PointT>::searchForModel() const {
  PlaneSearch s;
  switch (model_type_) {
    case pcl::SACMODEL_PLANE:
      s = PlaneSearch::anyOrientation();
      break;
    // An angle of 0 is no constraint, as in PCL's models: any plane.
    case pcl::SACMODEL_PERPENDICULAR_PLANE:
      s = eps_angle_ > 0.0 ? PlaneSearch::normalNear(axis_, eps_angle_)
                           : PlaneSearch::anyOrientation();
      break;
    case pcl::SACMODEL_PARALLEL_PLANE:
      s = eps_angle_ > 0.0 ? PlaneSearch::parallelTo(axis_, eps_angle_)
                           : PlaneSearch::anyOrientation();
      break;
    default:
      PCL_ERROR(
          "[pcl_terrain::HoughPlaneSegmentation::segment] Model type %d is not a plane model this "
          "class serves "
          "(SACMODEL_PLANE, SACMODEL_PERPENDICULAR_PLANE, SACMODEL_PARALLEL_PLANE).\n",
          model_type_);
      return std::nullopt;
  }
  if (model_type_ != pcl::SACMODEL_PLANE && eps_angle_ > 0.0 &&
      !(axis_.allFinite() && axis_.norm() > 0.0f)) {
    PCL_ERROR(
        "[pcl_terrain::HoughPlaneSegmentation::segment] The plane model needs an axis "
        "(setAxis).\n");
    return std::nullopt;
  }
  s.angular_resolution = std::min(s.angular_resolution, angular_resolution_);
  return s;
}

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
  makeModelAndMethod();
  if (ground_mode_) {
    segmentGround(inliers, model_coefficients);
    deinitCompute();
    return;
  }
  const std::optional<PlaneSearch> search = searchForModel();
  if (!search) {
    deinitCompute();
    return;
  }
  std::vector<float> x(indices_->size()), y(indices_->size()), z(indices_->size());
  for (std::size_t k = 0; k < indices_->size(); ++k) {
    const PointT& p = (*input_)[(*indices_)[k]];
    x[k] = p.x;
    y[k] = p.y;
    z[k] = p.z;
  }
  const DominantPlane plane =
      findDominantPlane(x.data(), y.data(), z.data(), x.size(), *search, threshold_);
  if (!plane.found) {
    PCL_ERROR("[pcl_terrain::HoughPlaneSegmentation::segment] No plane with 3 inliers found.\n");
    deinitCompute();
    return;
  }
  for (const int k : plane.inliers) inliers.indices.push_back((*indices_)[k]);
  Eigen::Vector3d n = plane.normal;
  double d = plane.offset;
  if (optimize_) {
    // The least-squares plane of the final inliers, as SACSegmentation's optimizeModelCoefficients.
    Eigen::Vector4d centroid = Eigen::Vector4d::Zero();
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
    // PCL leaves both untouched when no inlier is finite; then the voted plane stands.
    const unsigned used =
        pcl::computeMeanAndCovarianceMatrix(*input_, inliers.indices, covariance, centroid);
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
    Eigen::Vector3d fitted = solver.eigenvectors().col(0).normalized();
    if (used >= 3 && fitted.allFinite()) {
      if (fitted.dot(n) < 0) fitted = -fitted;
      n = fitted;
      d = -n.dot(centroid.head<3>());
    }
  }
  model_coefficients.values = {static_cast<float>(n.x()), static_cast<float>(n.y()),
                               static_cast<float>(n.z()), static_cast<float>(d)};
  deinitCompute();
}

template <typename PointT>
void HoughPlaneSegmentation<PointT>::segmentGround(pcl::PointIndices& inliers,
                                                   pcl::ModelCoefficients& model_coefficients) {
  classifier_.setInputCloud(input_);
  classifier_.setIndices(this->fake_indices_ ? pcl::IndicesPtr() : indices_);
  if (!classifier_.classify(classification_) || !classification_.max_bin.valid()) return;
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
}

}  // namespace pcl_terrain
