#pragma once

#include <pcl_terrain/common/degenerate_cloud.h>
#include <pcl_terrain/hough/hough_decision.h>
#include <pcl_terrain/hough/hough_plane_classifier.h>
#include <pcl_terrain/hough/level_kernel.h>

#include <pcl/console/print.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace pcl_terrain {

template <typename PointT>
HoughPlaneClassifier<PointT>::HoughPlaneClassifier()
    : HoughPlaneClassifier(HoughClassifierSettings()) {}

template <typename PointT>
HoughPlaneClassifier<PointT>::HoughPlaneClassifier(const HoughClassifierSettings& parameters) {
  setParameters(parameters);
}

template <typename PointT>
void HoughPlaneClassifier<PointT>::setParameters(const HoughClassifierSettings& parameters) {
  parameters.validate();
  parameters_ = parameters;
  space_ = std::make_shared<PlaneHoughSpace>(parameters_.effectiveSpace());
  updateVotingTransform();
}

template <typename PointT>
void HoughPlaneClassifier<PointT>::updateVotingTransform() {
  // q = robot_from_input p - sensor position: the robot frame's axes, origin at the sensor.
  Eigen::Isometry3d t = parameters_.mount.robotFromInput(input_frame_);
  t.translation() -= parameters_.mount.sensorPosition();
  voting_from_input_ = Eigen::Affine3f(t.matrix().cast<float>());
}

template <typename PointT>
void HoughPlaneClassifier<PointT>::setSensorMount(const SensorMount& mount) {
  editParameters([&](HoughClassifierSettings& p) { p.mount = mount; });
}

template <typename PointT>
void HoughPlaneClassifier<PointT>::setSensorHeight(double height) {
  editParameters([&](HoughClassifierSettings& p) {
    p.mount.transform.reset();
    p.mount.height = height;
  });
}

template <typename PointT>
void HoughPlaneClassifier<PointT>::setSensorAttitude(double pitch, double roll) {
  editParameters([&](HoughClassifierSettings& p) {
    p.mount.transform.reset();
    p.mount.pitch = pitch;
    p.mount.roll = roll;
  });
}

template <typename PointT>
void HoughPlaneClassifier<PointT>::setSensorTransform(const Eigen::Affine3f& robot_from_sensor) {
  if (!robot_from_sensor.matrix().allFinite())
    throw std::invalid_argument("sensor transform must be finite");
  setSensorMount(
      SensorMount::fromTransform(Eigen::Isometry3d(robot_from_sensor.matrix().cast<double>())));
}

template <typename PointT>
void HoughPlaneClassifier<PointT>::setInputFrame(CloudFrame frame) {
  input_frame_ = frame;
  updateVotingTransform();
}

template <typename PointT>
void HoughPlaneClassifier<PointT>::setRegionOfInterest(const std::optional<RobotRegion>& region) {
  if (region) region->validate();
  roi_ = region;
}

template <typename PointT>
void HoughPlaneClassifier<PointT>::setObstacleCheck(const ObstacleCheck& check) {
  editParameters([&](HoughClassifierSettings& p) { p.obstacle_check = check; });
}

template <typename PointT>
void HoughPlaneClassifier<PointT>::setRampFromRefinedPlane(bool enabled, double min_incline) {
  editParameters([&](HoughClassifierSettings& p) {
    p.ramp_from_refined_plane = enabled;
    p.ramp_min_incline = min_incline;
  });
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
  const Eigen::Matrix3f R = voting_from_input_.linear();
  const Eigen::Vector3f b = voting_from_input_.translation();
  // max_range (not in the seed): horizontal reach from the sensor in the Hough frame; 0 keeps every
  // point.
  const float range2 = static_cast<float>(parameters_.max_range * parameters_.max_range);
  // The region of interest is in the robot frame, whose x, y are the Hough frame's plus the
  // sensor's.
  const Eigen::Vector3d sensor = parameters_.mount.sensorPosition();
  const bool has_roi = roi_.has_value();
  const float rx0 = has_roi ? static_cast<float>(roi_->x_min - sensor.x()) : 0.0f;
  const float rx1 = has_roi ? static_cast<float>(roi_->x_max - sensor.x()) : 0.0f;
  const float ry0 = has_roi ? static_cast<float>(roi_->y_min - sensor.y()) : 0.0f;
  const float ry1 = has_roi ? static_cast<float>(roi_->y_max - sensor.y()) : 0.0f;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::size_t n = 0, finite = 0, all_finite = 0;
  if (this->fake_indices_ && !has_roi) {
    // No indices: level every point in place order. No compaction, so the loop vectorises;
    // non-finite points stay non-finite and cast no vote.
    const PointT* points = input_->data();
    const std::size_t size = indices_->size();
    // PCL's xyz point types start with x, y, z and a padding float: the levelling kernel reads
    // the records directly (SSE2, the same arithmetic as the loops below).
    const char* first = reinterpret_cast<const char*>(points);
    const bool records = size > 0 && sizeof(PointT) % sizeof(float) == 0 &&
                         sizeof(PointT) >= 4 * sizeof(float) &&
                         reinterpret_cast<const char*>(&points[0].x) == first &&
                         reinterpret_cast<const char*>(&points[0].y) == first + sizeof(float) &&
                         reinterpret_cast<const char*>(&points[0].z) == first + 2 * sizeof(float);
    if (!(range2 > 0.0f) && records) {
      const float a[9] = {R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1),
                          R(1, 2), R(2, 0), R(2, 1), R(2, 2)};
      const float t[3] = {b.x(), b.y(), b.z()};
      finite = detail::levelRecords(&points[0].x, sizeof(PointT) / sizeof(float), size, a, t, xs,
                                    ys, zs);
      all_finite = finite;
    } else if (!(range2 > 0.0f)) {
      // The finite points counted in the same pass, without a branch so that it stays vectorised:
      // (x - x) + (y - y) + (z - z) is 0 for a finite point and NaN if a coordinate is infinite or
      // NaN, exactly std::isfinite of all three.
      for (std::size_t i = 0; i < size; ++i) {
        const PointT& p = points[i];
        xs[i] = R(0, 0) * p.x + R(0, 1) * p.y + R(0, 2) * p.z + b.x();
        ys[i] = R(1, 0) * p.x + R(1, 1) * p.y + R(1, 2) * p.z + b.y();
        zs[i] = R(2, 0) * p.x + R(2, 1) * p.y + R(2, 2) * p.z + b.z();
        finite += ((p.x - p.x) + (p.y - p.y) + (p.z - p.z) == 0.0f) ? 1 : 0;
      }
      all_finite = finite;
    } else {
      for (std::size_t i = 0; i < size; ++i) {
        const PointT& p = points[i];
        xs[i] = R(0, 0) * p.x + R(0, 1) * p.y + R(0, 2) * p.z + b.x();
        ys[i] = R(1, 0) * p.x + R(1, 1) * p.y + R(1, 2) * p.z + b.y();
        zs[i] = R(2, 0) * p.x + R(2, 1) * p.y + R(2, 2) * p.z + b.z();
      }
      // Points beyond the range become non-finite: they cast no vote and count nowhere.
      for (std::size_t i = 0; i < size; ++i) {
        const bool is_finite = std::isfinite(xs[i]) && std::isfinite(ys[i]) && std::isfinite(zs[i]);
        const bool keep = is_finite && xs[i] * xs[i] + ys[i] * ys[i] <= range2;
        all_finite += is_finite ? 1 : 0;
        finite += keep ? 1 : 0;
        if (!keep) xs[i] = ys[i] = zs[i] = nan;
      }
    }
    n = size;
  } else {
    for (const auto index : *indices_) {
      const PointT& p = (*input_)[index];
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) continue;
      xs[n] = R(0, 0) * p.x + R(0, 1) * p.y + R(0, 2) * p.z + b.x();
      ys[n] = R(1, 0) * p.x + R(1, 1) * p.y + R(1, 2) * p.z + b.y();
      zs[n] = R(2, 0) * p.x + R(2, 1) * p.y + R(2, 2) * p.z + b.z();
      if (has_roi && !(xs[n] >= rx0 && xs[n] <= rx1 && ys[n] >= ry0 && ys[n] <= ry1)) continue;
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
  const bool whole_organized_cloud = input_->isOrganized() && this->fake_indices_ && !roi_;
  // Valid pixels of the sensor, wherever they lie: max_range decides which vote, not whether the
  // frame is usable.
  const double valid_fraction = input_->empty() ? 0.0
                                                : static_cast<double>(pts.finite_any_range) /
                                                      static_cast<double>(input_->size());
  // One repeated return, all at the origin, all no-returns: no terrain however many points
  // (issue 30: a cloud of one point repeated was "obstacle").
  DegenerateCloudCheck degenerate;
  for (const auto i : *indices_) {
    const PointT& p = (*input_)[static_cast<std::size_t>(i)];
    degenerate.add(p.x, p.y, p.z);
    if (degenerate.distinct()) break;
  }
  if (!degenerate.distinct()) {
    result.status = Status::InsufficientData;
    result.error = "insufficient data: " + degenerate.reason();
    deinitCompute();
    return false;
  }
  if (finite < req.min_points ||
      (whole_organized_cloud && valid_fraction < req.min_valid_fraction)) {
    result.status = Status::InsufficientData;
    result.error = "insufficient data: " + std::to_string(finite) + " finite points (need " +
                   std::to_string(req.min_points) + ")";
    if (whole_organized_cloud)
      result.error += ", " + std::to_string(static_cast<int>(std::round(100.0 * valid_fraction))) +
                      "% valid pixels (need " +
                      std::to_string(static_cast<int>(std::round(100.0 * req.min_valid_fraction))) +
                      "%)";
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
void HoughPlaneClassifier<PointT>::planeInliers(const TerrainClassification& result,
                                                double max_distance, pcl::Indices& inliers) {
  inliers.clear();
  if (result.status != Status::Ok || !initCompute()) return;
  // n . (A p + b) = d  <=>  (A^T n) . p = d - n . b: test in the input frame without levelling
  // every point.
  const Eigen::Vector3f n = result.plane.normal().cast<float>();
  const Eigen::Vector3f n_input = voting_from_input_.linear().transpose() * n;
  const float d = static_cast<float>(result.plane.d) - n.dot(voting_from_input_.translation());
  const float tol = static_cast<float>(max_distance);
  const Eigen::Vector3d sensor = parameters_.mount.sensorPosition();
  for (const auto index : *indices_) {
    const PointT& p = (*input_)[index];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) continue;
    const Eigen::Vector3f q(p.x, p.y, p.z);
    if (!(std::abs(n_input.dot(q) - d) <= tol)) continue;
    if (roi_) {
      const Eigen::Vector3f v = voting_from_input_ * q;
      if (!roi_->contains(v.x() + sensor.x(), v.y() + sensor.y())) continue;
    }
    inliers.push_back(index);
  }
  deinitCompute();
}

}  // namespace pcl_terrain
