#pragma once

#include <pcl_terrain/common/coordinate_range.h>
#include <pcl_terrain/ground/hough_ground_segmentation.h>
#include <pcl_terrain/hough/label_cloud.h>

#include <pcl/common/point_tests.h>
#include <pcl/console/print.h>

#include <chrono>
#include <cmath>

namespace pcl_terrain {

template <typename PointT>
HoughGroundSegmentation<PointT>::HoughGroundSegmentation(bool extract_removed_indices)
    : HoughGroundSegmentation(GroundSegmentationSettings(), extract_removed_indices) {}

template <typename PointT>
HoughGroundSegmentation<PointT>::HoughGroundSegmentation(const GroundSegmentationSettings& settings,
                                                         bool extract_removed_indices)
    : pcl::FilterIndices<PointT>(extract_removed_indices), core_(settings) {
  filter_name_ = "HoughGroundSegmentation";
}

template <typename PointT>
void HoughGroundSegmentation<PointT>::setSettings(const GroundSegmentationSettings& settings) {
  core_.setSettings(settings);
}

template <typename PointT>
void HoughGroundSegmentation<PointT>::setSensorMount(const SensorMount& mount) {
  editSettings([&](GroundSegmentationSettings& s) { s.mount = mount; });
}

template <typename PointT>
void HoughGroundSegmentation<PointT>::setInputFrame(CloudFrame frame) {
  editSettings([&](GroundSegmentationSettings& s) { s.input_frame = frame; });
}

template <typename PointT>
void HoughGroundSegmentation<PointT>::setRange(double min_range, double max_range) {
  editSettings([&](GroundSegmentationSettings& s) {
    s.zones.min_range = min_range;
    s.zones.max_range = max_range;
  });
}

template <typename PointT>
void HoughGroundSegmentation<PointT>::setUsePriors(bool use) {
  editSettings([&](GroundSegmentationSettings& s) { s.use_priors = use; });
}

template <typename PointT>
bool HoughGroundSegmentation<PointT>::gatherPoints(GroundSegmentationResult& result) {
  const std::size_t n = indices_->size();
  x_.resize(n);
  y_.resize(n);
  z_.resize(n);
  float max_abs = 0.f;
  for (std::size_t j = 0; j < n; ++j) {
    const PointT& p = (*input_)[(*indices_)[j]];
    x_[j] = p.x;
    y_[j] = p.y;
    z_[j] = p.z;
    // NaN compares false and keeps max_abs; infinite points never vote (non-finite).
    const float m = std::max(std::fabs(p.x), std::max(std::fabs(p.y), std::fabs(p.z)));
    if (m > max_abs && std::isfinite(m)) max_abs = m;
  }
  result.origin_offset.setZero();
  if (max_abs > kLargeCoordinate) {
    // Georeferenced: re-centre in double precision, so that float arithmetic downstream keeps its
    // cm.
    CoordinateRange range;
    for (std::size_t j = 0; j < n; ++j) {
      const PointT& p = (*input_)[(*indices_)[j]];
      range.add(j, p.x, p.y, p.z);
    }
    const Eigen::Vector3d offset = range.recentringOffset();
    result.origin_offset = offset;
    for (std::size_t j = 0; j < n; ++j) {
      const PointT& p = (*input_)[(*indices_)[j]];
      x_[j] = static_cast<float>(p.x - offset.x());
      y_[j] = static_cast<float>(p.y - offset.y());
      z_[j] = static_cast<float>(p.z - offset.z());
    }
  }
  return n > 0;
}

template <typename PointT>
bool HoughGroundSegmentation<PointT>::run(GroundSegmentationResult& result) {
  // Buffers grown to a larger scan than any before are allocated before the clock starts: time_ms
  // is the segmentation, as on every later scan of that size.
  const std::size_t n = indices_->size();
  if (x_.size() < n) {
    x_.resize(n);
    y_.resize(n);
    z_.resize(n);
  }
  core_.reserve(n);
  const auto start = std::chrono::steady_clock::now();
  const double cpu_start = threadCpuMs();
  result = GroundSegmentationResult();
  gatherPoints(result);
  const bool ok = core_.segment(x_.data(), y_.data(), z_.data(), x_.size(), result);
  if (!ok) PCL_ERROR("[pcl_terrain::%s::segment] %s\n", filter_name_.c_str(), result.error.c_str());
  result.wall_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  result.time_ms = threadCpuMs() - cpu_start;
  result_ = result;
  return ok;
}

template <typename PointT>
bool HoughGroundSegmentation<PointT>::segment(GroundSegmentationResult& result) {
  if (!initCompute()) {
    result = GroundSegmentationResult();
    result.error = "no input cloud";
    PCL_ERROR("[pcl_terrain::%s::segment] No input cloud given.\n", filter_name_.c_str());
    result_ = result;
    return false;
  }
  const bool ok = run(result);
  deinitCompute();
  return ok;
}

template <typename PointT>
bool HoughGroundSegmentation<PointT>::segment(pcl::PointCloud<pcl::PointXYZL>& labels,
                                              GroundSegmentationResult& result) {
  labels.clear();
  if (!segment(result) && result.error == "no input cloud") return false;
  // The ground among the indexed points, in the order segment() saw them.
  pcl::Indices ground;
  const std::vector<std::uint8_t>& l = core_.labels();
  for (std::size_t j = 0; j < l.size(); ++j)
    if (l[j] == kGroundLabel) ground.push_back((*indices_)[j]);
  labels = labelCloud(*input_, ground);
  return result.status == Status::Ok;
}

template <typename PointT>
void HoughGroundSegmentation<PointT>::applyFilter(pcl::Indices& indices) {
  indices.clear();
  if (removed_indices_) removed_indices_->clear();
  run(result_);
  const std::vector<std::uint8_t>& l = core_.labels();
  indices.reserve(l.size());
  // A non-finite point is removed in both modes, as PCL's PassThrough does (a ground point is
  // always finite, so only the negative mode needs the test).
  for (std::size_t j = 0; j < l.size(); ++j) {
    const auto index = (*indices_)[j];
    const bool ground = l[j] == kGroundLabel;
    if (ground ? !negative_ : negative_ && pcl::isXYZFinite((*input_)[index])) {
      indices.push_back(index);
    } else if (extract_removed_indices_) {
      removed_indices_->push_back(index);
    }
  }
}

}  // namespace pcl_terrain
