#pragma once
/// \file hough_plane_segmentation.h
/// \brief The dominant plane by Hough voting, with pcl::SACSegmentation's interface.

#include <pcl_terrain/hough/dominant_plane.h>
#include <pcl_terrain/hough/hough_plane_classifier.h>

#include <pcl/ModelCoefficients.h>
#include <pcl/PointIndices.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/sample_consensus/sac.h>
#include <pcl/sample_consensus/sac_model.h>
#include <pcl/search/search.h>

#include <optional>

namespace pcl_terrain {

/// \brief Drop-in for pcl::SACSegmentation<PointT> on plane models: PCL's tutorial code compiles
/// and runs with only the type changed. Deterministic, and its cost does not depend on the inlier
/// ratio.
///
/// - SACMODEL_PLANE: any plane (votes around three ups, findDominantPlane), inliers within the
///   distance threshold, coefficients {a, b, c, d} (a x + b y + c z + d = 0, unit normal) in the
///   input frame, as SACSegmentation gives them.
/// - SACMODEL_PERPENDICULAR_PLANE: planes whose normal is within setEpsAngle() of setAxis() (PCL's
///   meaning: the plane is perpendicular to the axis); SACMODEL_PARALLEL_PLANE: planes parallel to
///   it.
/// - With a sensor mount (setSensorMount/Height/Attitude or setParameters): the ground-plane search
/// of
///   the Hough classifier instead (the seed's ranges around the levelled robot's up), for a robot's
///   floor: the plane with most votes in that space, refined.
/// The method is always the Hough transform: setMethodType() accepts any of PCL's methods and
/// records it; setMaxIterations(), setProbability(), setNumberOfThreads() and setSamplesMaxDist()
/// are accepted and recorded (there are no random samples). getModel() and getMethod() give PCL's
/// model object and a HoughSampleConsensus on it. Other model types are refused with PCL_ERROR and
/// an empty result.
template <typename PointT>
class HoughPlaneSegmentation : public pcl::PCLBase<PointT> {
 public:
  using Ptr = std::shared_ptr<HoughPlaneSegmentation<PointT>>;
  using ConstPtr = std::shared_ptr<const HoughPlaneSegmentation<PointT>>;

  /// \brief Segmentation of SACMODEL_PLANE, any orientation, threshold 0.05 m.
  HoughPlaneSegmentation() = default;

  /// \brief pcl::SacModel to find: SACMODEL_PLANE, SACMODEL_PERPENDICULAR_PLANE or
  /// SACMODEL_PARALLEL_PLANE.
  void setModelType(int model) { model_type_ = model; }
  /// \brief The model type.
  int getModelType() const { return model_type_; }
  /// \brief Accepted for pcl::SACSegmentation compatibility and recorded; the method is the Hough
  /// transform.
  void setMethodType(int method) { method_type_ = method; }
  /// \brief The method type as set (the computation is the Hough transform whatever it says).
  int getMethodType() const { return method_type_; }
  /// \brief Largest distance of an inlier from the plane [m]; throws std::invalid_argument unless
  /// finite and > 0.
  void setDistanceThreshold(double threshold);
  /// \brief Largest distance of an inlier from the plane [m].
  double getDistanceThreshold() const { return threshold_; }
  /// \brief true: the coefficients are the least-squares plane of the final inliers; false: the
  /// plane of the refinement before that last fit (both are refined; there is no unrefined sample
  /// plane).
  void setOptimizeCoefficients(bool optimize) { optimize_ = optimize; }
  /// \brief Whether the final least-squares fit runs.
  bool getOptimizeCoefficients() const { return optimize_; }
  /// \brief Accepted and ignored (no random samples are drawn).
  void setMaxIterations(int iterations) { max_iterations_ = iterations; }
  /// \brief As set.
  int getMaxIterations() const { return max_iterations_; }
  /// \brief Accepted and ignored (the result is deterministic).
  void setProbability(double probability) { probability_ = probability; }
  /// \brief As set.
  double getProbability() const { return probability_; }
  /// \brief The axis of the perpendicular and parallel plane models (input frame; need not be
  /// unit).
  void setAxis(const Eigen::Vector3f& axis) { axis_ = axis; }
  /// \brief The axis.
  Eigen::Vector3f getAxis() const { return axis_; }
  /// \brief Largest angle between the plane and the axis constraint [rad]; 0 (the default, as in
  /// PCL) means no constraint; throws std::invalid_argument unless 0 or in (0, 89] deg.
  void setEpsAngle(double eps);
  /// \brief The angle tolerance [rad].
  double getEpsAngle() const { return eps_angle_; }
  /// \brief Accepted for pcl::SACSegmentation compatibility and recorded (0 = automatic): the vote
  /// is single-threaded, and faster than a parallel RANSAC; throws std::invalid_argument if < 0.
  void setNumberOfThreads(int threads);
  /// \brief The number of threads as set.
  int getNumberOfThreads() const { return threads_; }
  /// \brief Accepted and recorded: RANSAC draws its samples within this radius [m]; the Hough
  /// transform draws none. \param[in] search unused; may be null
  void setSamplesMaxDist(const double& radius, typename pcl::search::Search<PointT>::Ptr search);
  /// \brief The sample radius as set [m] (0: none).
  void getSamplesMaxDist(double& radius) const { radius = samples_radius_; }
  /// \brief PCL's model of the model type on the last segment()'s input and indices (axis and angle
  /// set), to evaluate its coefficients with PCL's own calls (getDistancesToModel,
  /// selectWithinDistance); null before segment() or for a model type that is not a plane model.
  typename pcl::SampleConsensusModel<PointT>::Ptr getModel() const { return model_; }
  /// \brief A HoughSampleConsensus on getModel() with the distance threshold and angular
  /// resolution, as SACSegmentation's method object; it has not run (segment() votes itself):
  /// computeModel() repeats the search through PCL's model. Null when getModel() is.
  typename pcl::SampleConsensus<PointT>::Ptr getMethod() const { return method_; }
  /// \brief Angle step of the votes [rad] (default 5 deg; the refinement makes the plane exact).
  void setAngularResolution(double resolution);
  /// \brief Angle step of the votes [rad].
  double getAngularResolution() const { return angular_resolution_; }

  /// \brief Ground-plane mode: Hough space and sensor mount of the classifier; throws
  /// std::invalid_argument if impossible.
  void setParameters(const HoughClassifierSettings& parameters);
  /// \brief The classifier's parameters (used in ground-plane mode).
  const HoughClassifierSettings& getParameters() const { return classifier_.getParameters(); }
  /// \brief Ground-plane mode with this mount (height [m], pitch, roll, yaw [rad]).
  void setSensorMount(const SensorMount& mount);
  /// \brief Ground-plane mode with a sensor this high above the robot's floor [m].
  void setSensorHeight(double height);
  /// \brief Ground-plane mode with this sensor pitch (positive looking down) and roll [rad].
  void setSensorAttitude(double pitch, double roll);
  /// \brief Whether segment() searches the robot's ground plane (a mount or parameters were set).
  bool isGroundPlaneMode() const { return ground_mode_; }
  /// \brief The classification computed by the last ground-plane segment() call.
  const TerrainClassification& getClassification() const { return classification_; }

  /// \brief Inliers of the dominant plane and its coefficients in the input frame; both empty (with
  /// PCL_ERROR) if none was found or the model type is not a plane model.
  void segment(pcl::PointIndices& inliers, pcl::ModelCoefficients& model_coefficients);

 protected:
  using pcl::PCLBase<PointT>::input_;
  using pcl::PCLBase<PointT>::indices_;
  using pcl::PCLBase<PointT>::initCompute;
  using pcl::PCLBase<PointT>::deinitCompute;

 private:
  /// \brief The classifier's ground search (the behaviour before the general search existed).
  void segmentGround(pcl::PointIndices& inliers, pcl::ModelCoefficients& model_coefficients);
  /// \brief The search of the model type; nullopt (with PCL_ERROR) if the type is not a plane
  /// model.
  std::optional<PlaneSearch> searchForModel() const;
  /// \brief getModel() and getMethod() for the current input, indices and model type.
  void makeModelAndMethod();

  int model_type_ = pcl::SACMODEL_PLANE;
  int method_type_ = pcl::SAC_RANSAC;
  double threshold_ = 0.05;
  bool optimize_ = true;
  int max_iterations_ = 50;
  double probability_ = 0.99;
  Eigen::Vector3f axis_ = Eigen::Vector3f::UnitZ();
  double eps_angle_ = 0.0;
  int threads_ = 0;
  double samples_radius_ = 0.0;
  typename pcl::SampleConsensusModel<PointT>::Ptr model_;
  typename pcl::SampleConsensus<PointT>::Ptr method_;
  double angular_resolution_ = deg2rad(5.0);
  bool ground_mode_ = false;
  HoughPlaneClassifier<PointT> classifier_;
  TerrainClassification classification_;
};

}  // namespace pcl_terrain

#ifdef PCL_NO_PRECOMPILE
#include <pcl_terrain/hough/impl/hough_plane_segmentation.hpp>
#endif
