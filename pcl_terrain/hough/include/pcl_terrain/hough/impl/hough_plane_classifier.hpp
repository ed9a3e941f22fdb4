#pragma once

#include <pcl_terrain/hough/hough_decision.h>
#include <pcl_terrain/hough/hough_plane_classifier.h>

#include <pcl/console/print.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace pcl_terrain {

template <typename PointT>
HoughPlaneClassifier<PointT>::HoughPlaneClassifier() : HoughPlaneClassifier(HoughClassifierParameters()) {}

template <typename PointT>
HoughPlaneClassifier<PointT>::HoughPlaneClassifier(const HoughClassifierParameters& parameters) {
  setParameters(parameters);
}

template <typename PointT>
void HoughPlaneClassifier<PointT>::setParameters(const HoughClassifierParameters& parameters) {
  parameters.validate();
  parameters_ = parameters;
  space_ = std::make_shared<PlaneHoughSpace>(parameters_.effectiveSpace());
  robot_from_sensor_ = robotFromSensorRotation(parameters_.mount.pitch, parameters_.mount.roll);
}

template <typename PointT>
void HoughPlaneClassifier<PointT>::setSensorHeight(double height) {
  HoughClassifierParameters p = parameters_;
  p.mount.height = height;
  setParameters(p);
}

template <typename PointT>
void HoughPlaneClassifier<PointT>::setSensorAttitude(double pitch, double roll) {
  HoughClassifierParameters p = parameters_;
  p.mount.pitch = pitch;
  p.mount.roll = roll;
  setParameters(p);
}

template <typename PointT>
void HoughPlaneClassifier<PointT>::setObstacleCheck(const ObstacleCheck& check) {
  HoughClassifierParameters p = parameters_;
  p.obstacle_check = check;
  setParametersKeepingRotation(p);
}

template <typename PointT>
void HoughPlaneClassifier<PointT>::setRampFromRefinedPlane(bool enabled, double min_incline) {
  HoughClassifierParameters p = parameters_;
  p.ramp_from_refined_plane = enabled;
  p.ramp_min_incline = min_incline;
  setParametersKeepingRotation(p);
}

template <typename PointT>
void HoughPlaneClassifier<PointT>::setParametersKeepingRotation(const HoughClassifierParameters& parameters) {
  const Eigen::Matrix3f rotation = robot_from_sensor_;  // a full transform given before stays in force
  setParameters(parameters);
  robot_from_sensor_ = rotation;
}

template <typename PointT>
void HoughPlaneClassifier<PointT>::setSensorTransform(const Eigen::Affine3f& robot_from_sensor) {
  if (!robot_from_sensor.matrix().allFinite())
    throw std::invalid_argument("sensor transform must be finite");
  HoughClassifierParameters p = parameters_;
  p.mount.height = robot_from_sensor.translation().z();
  p.mount.pitch = 0.0;
  p.mount.roll = 0.0;
  setParameters(p);
  robot_from_sensor_ = robot_from_sensor.rotation();
}

template <typename PointT>
void HoughPlaneClassifier<PointT>::levelPoints(LevelledPoints& out) {
  if (!initCompute()) {
    out.x.clear();
    out.y.clear();
    out.z.clear();
    return;
  }
  // Sized once and trimmed at the end: this runs on every point of every frame.
  out.x.resize(indices_->size());
  out.y.resize(indices_->size());
  out.z.resize(indices_->size());
  float* xs = out.x.data();
  float* ys = out.y.data();
  float* zs = out.z.data();
  const Eigen::Matrix3f& R = robot_from_sensor_;
  // max_range (not in the seed): horizontal reach in the levelled frame; 0 keeps every point.
  const float range2 = static_cast<float>(parameters_.max_range * parameters_.max_range);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::size_t n = 0, finite = 0, all_finite = 0;
  if (indices_->size() == input_->size()) {
    // No indices: rotate every point in place order. No compaction, so the loop vectorises;
    // non-finite points stay non-finite and cast no vote.
    const PointT* points = input_->data();
    for (std::size_t i = 0; i < indices_->size(); ++i) {
      const PointT& p = points[i];
      xs[i] = R(0, 0) * p.x + R(0, 1) * p.y + R(0, 2) * p.z;
      ys[i] = R(1, 0) * p.x + R(1, 1) * p.y + R(1, 2) * p.z;
      zs[i] = R(2, 0) * p.x + R(2, 1) * p.y + R(2, 2) * p.z;
    }
    if (range2 > 0.0f) {
      // Points beyond the range become non-finite: they cast no vote and count nowhere.
      for (std::size_t i = 0; i < indices_->size(); ++i) {
        const bool is_finite = std::isfinite(xs[i]) && std::isfinite(ys[i]) && std::isfinite(zs[i]);
        const bool keep = is_finite && xs[i] * xs[i] + ys[i] * ys[i] <= range2;
        all_finite += is_finite ? 1 : 0;
        finite += keep ? 1 : 0;
        if (!keep) xs[i] = ys[i] = zs[i] = nan;
      }
    } else {
      for (std::size_t i = 0; i < indices_->size(); ++i) {
        const PointT& p = points[i];
        finite += (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) ? 1 : 0;
      }
      all_finite = finite;
    }
    n = indices_->size();
  } else {
    for (const auto index : *indices_) {
      const PointT& p = (*input_)[index];
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) continue;
      xs[n] = R(0, 0) * p.x + R(0, 1) * p.y + R(0, 2) * p.z;
      ys[n] = R(1, 0) * p.x + R(1, 1) * p.y + R(1, 2) * p.z;
      zs[n] = R(2, 0) * p.x + R(2, 1) * p.y + R(2, 2) * p.z;
      ++all_finite;
      if (range2 > 0.0f && !(xs[n] * xs[n] + ys[n] * ys[n] <= range2)) continue;
      ++n;
    }
    finite = n;
  }
  out.finite = finite;
  out.finite_any_range = all_finite;
  out.x.resize(n);
  out.y.resize(n);
  out.z.resize(n);
  deinitCompute();
}

template <typename PointT>
bool HoughPlaneClassifier<PointT>::classify(TerrainClassification& result) {
  result = TerrainClassification();
  const auto start = std::chrono::steady_clock::now();
  if (!initCompute()) {
    result.error = "no input cloud";
    PCL_ERROR("[pcl_terrain::%s::classify] No input cloud given.\n", getClassName().c_str());
    return false;
  }
  LevelledPoints& pts = levelled_;
  levelPoints(pts);
  const std::size_t finite = pts.finite;
  const DataRequirements& req = parameters_.requirements;
  result.points = finite;
  const bool whole_organized_cloud = input_->isOrganized() && indices_->size() == input_->size();
  // Valid pixels of the sensor, wherever they lie: max_range decides which vote, not whether the frame is usable.
  const double valid_fraction =
      input_->empty() ? 0.0 : static_cast<double>(pts.finite_any_range) / static_cast<double>(input_->size());
  if (finite < req.min_points || (whole_organized_cloud && valid_fraction < req.min_valid_fraction)) {
    result.status = ClassificationStatus::InsufficientData;
    result.error = "insufficient data: " + std::to_string(finite) + " finite points (need " +
                   std::to_string(req.min_points) + ")";
    if (whole_organized_cloud)
      result.error += ", " + std::to_string(static_cast<int>(std::round(100.0 * valid_fraction))) +
                      "% valid pixels (need " +
                      std::to_string(static_cast<int>(std::round(100.0 * req.min_valid_fraction))) + "%)";
    deinitCompute();
    return false;
  }

  if (space_.use_count() > 1) space_ = std::make_shared<PlaneHoughSpace>(*space_);
  space_->reset();
  const PlaneHoughSpace::Ptr& space = space_;
  space->vote(pts.x.data(), pts.y.data(), pts.z.data(), pts.x.size(), kernel_);
  decideTerrainClass(*space, pts.view(), parameters_, result, pts.finite);
  result.space = space;
  result.time_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  deinitCompute();
  return true;
}

template <typename PointT>
void HoughPlaneClassifier<PointT>::planeInliers(const TerrainClassification& result, double max_distance,
                                                pcl::Indices& inliers) {
  inliers.clear();
  if (result.status != ClassificationStatus::Ok || !initCompute()) return;
  const Eigen::Vector3f n = result.plane.normal().cast<float>();
  // n_robot . (R p) = (R^T n_robot) . p: test in the input frame without levelling every point.
  const Eigen::Vector3f n_sensor = robot_from_sensor_.transpose() * n;
  const float d = static_cast<float>(result.plane.d);
  const float tol = static_cast<float>(max_distance);
  for (const auto index : *indices_) {
    const PointT& p = (*input_)[index];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) continue;
    if (std::abs(n_sensor.dot(Eigen::Vector3f(p.x, p.y, p.z)) - d) <= tol) inliers.push_back(index);
  }
  deinitCompute();
}

}  // namespace pcl_terrain
