#pragma once
/// \file hough_plane_segmentation.h
/// \brief The dominant plane by Hough voting, with pcl::SACSegmentation's interface.

#include <pcl_terrain/hough/hough_plane_classifier.h>

#include <pcl/ModelCoefficients.h>
#include <pcl/PointIndices.h>

namespace pcl_terrain {

/// \brief Drop-in for pcl::SACSegmentation<PointT> with SACMODEL_PLANE: finds the bin with most
/// hits (bin_max), refines its plane from its voters and returns the inliers within the distance
/// threshold and the plane as a x + b y + c z + d = 0 in the input frame.
///
/// Unlike RANSAC it is deterministic and its cost does not depend on the inlier ratio; it only finds
/// planes inside the Hough space's angle and distance ranges (set them with setParameters; the
/// defaults are the seed's, for a sensor about 0.5 m above a floor).
template <typename PointT>
class HoughPlaneSegmentation : public pcl::PCLBase<PointT> {
 public:
  using Ptr = std::shared_ptr<HoughPlaneSegmentation<PointT>>;
  using ConstPtr = std::shared_ptr<const HoughPlaneSegmentation<PointT>>;

  /// \brief Segmentation with the paper's Hough space.
  HoughPlaneSegmentation() = default;

  /// \brief Hough space and sensor mount; throws std::invalid_argument if impossible.
  void setParameters(const HoughClassifierParameters& parameters) { classifier_.setParameters(parameters); }
  /// \brief Hough space and sensor mount.
  const HoughClassifierParameters& getParameters() const { return classifier_.getParameters(); }
  /// \brief Largest distance of an inlier from the plane [m], as in SACSegmentation.
  void setDistanceThreshold(double threshold) { threshold_ = threshold; }
  /// \brief Largest distance of an inlier from the plane [m].
  double getDistanceThreshold() const { return threshold_; }
  /// \brief The classification computed by the last segment() call.
  const TerrainClassification& getClassification() const { return classification_; }

  /// \brief Inliers of the dominant plane and its coefficients; both empty if none was found.
  void segment(pcl::PointIndices& inliers, pcl::ModelCoefficients& model_coefficients);

 protected:
  using pcl::PCLBase<PointT>::input_;
  using pcl::PCLBase<PointT>::indices_;
  using pcl::PCLBase<PointT>::initCompute;
  using pcl::PCLBase<PointT>::deinitCompute;

 private:
  HoughPlaneClassifier<PointT> classifier_;
  double threshold_ = 0.05;
  TerrainClassification classification_;
};

}  // namespace pcl_terrain

#ifdef PCL_NO_PRECOMPILE
#include <pcl_terrain/hough/impl/hough_plane_segmentation.hpp>
#endif
