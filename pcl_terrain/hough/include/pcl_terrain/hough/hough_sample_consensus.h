#pragma once
/// \file hough_sample_consensus.h
/// \brief A pcl::SampleConsensus that finds PCL's plane models by Hough voting instead of random
/// samples.

#include <pcl_terrain/hough/dominant_plane.h>

#include <pcl/sample_consensus/sac.h>
#include <pcl/sample_consensus/sac_model.h>

namespace pcl_terrain {

/// \brief Drop-in for pcl::RandomSampleConsensus<PointT> on plane models: code written as
/// `pcl::RandomSampleConsensus<PointT> sac(model, 0.05); sac.computeModel(); sac.getInliers(i);
/// sac.getModelCoefficients(c);` works with only the type changed.
///
/// Models: pcl::SampleConsensusModelPlane (any plane), ...PerpendicularPlane (normal within the
/// model's eps angle of its axis), ...ParallelPlane (parallel to the axis), ...NormalPlane and
/// ...NormalParallelPlane (found as a plane; the inliers are the model's own selection, which
/// weighs the point normals). The plane is the dominant one of findDominantPlane(); the inliers and
/// their definition are the model's (selectWithinDistance at the threshold), so they mean exactly
/// what RANSAC's mean. Deterministic: no random samples; max iterations and probability are unused.
template <typename PointT>
class HoughSampleConsensus : public pcl::SampleConsensus<PointT> {
  using SampleConsensusModelPtr = typename pcl::SampleConsensusModel<PointT>::Ptr;

 public:
  using Ptr = std::shared_ptr<HoughSampleConsensus<PointT>>;
  using ConstPtr = std::shared_ptr<const HoughSampleConsensus<PointT>>;

  /// \brief On a PCL plane model; the threshold is set later with setDistanceThreshold().
  explicit HoughSampleConsensus(const SampleConsensusModelPtr& model)
      : pcl::SampleConsensus<PointT>(model) {}
  /// \brief On a PCL plane model with the inlier distance threshold [m].
  HoughSampleConsensus(const SampleConsensusModelPtr& model, double threshold)
      : pcl::SampleConsensus<PointT>(model, threshold) {}

  /// \brief Angle step of the votes [rad] (default 5 deg; the refinement makes the plane exact);
  /// throws std::invalid_argument unless in (0, 30] deg.
  void setAngularResolution(double resolution);
  /// \brief Angle step of the votes [rad].
  double getAngularResolution() const { return angular_resolution_; }

  /// \brief Finds the plane; false (with PCL_ERROR) if the model is not a plane model, has no
  /// input, the threshold is not finite and > 0, or no plane with 3 inliers exists.
  bool computeModel(int debug_verbosity_level = 0) override;

 protected:
  using pcl::SampleConsensus<PointT>::sac_model_;
  using pcl::SampleConsensus<PointT>::model_;
  using pcl::SampleConsensus<PointT>::inliers_;
  using pcl::SampleConsensus<PointT>::model_coefficients_;
  using pcl::SampleConsensus<PointT>::threshold_;
  using pcl::SampleConsensus<PointT>::iterations_;

 private:
  double angular_resolution_ = 0.0873;  // 5 deg
};

}  // namespace pcl_terrain

#ifdef PCL_NO_PRECOMPILE
#include <pcl_terrain/hough/impl/hough_sample_consensus.hpp>
#endif
