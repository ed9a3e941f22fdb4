#pragma once
/// \file range_image_preprocessor.hpp
/// \brief Template body of RangeImagePreprocessor.

#include <pcl_terrain/common/range_image_preprocessor.h>

#include <pcl/console/print.h>

#include <Eigen/Geometry>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace pcl_terrain {

template <typename PointT>
void RangeImagePreprocessor<PointT>::setSettings(const RangeImageSettings& settings) {
  settings.validate();
  settings_ = settings;
}

template <typename PointT>
void RangeImagePreprocessor<PointT>::addMaskRegion(const PixelRect& rect) {
  editSettings([&](RangeImageSettings& s) { s.masks.push_back(rect); });
}

template <typename PointT>
void RangeImagePreprocessor<PointT>::setJumpThreshold(double absolute, double relative) {
  editSettings([&](RangeImageSettings& s) {
    s.jump_absolute = absolute;
    s.jump_relative = relative;
  });
}

template <typename PointT>
void RangeImagePreprocessor<PointT>::setMixedMargin(double fraction) {
  editSettings([&](RangeImageSettings& s) { s.mixed_margin = fraction; });
}

template <typename PointT>
void RangeImagePreprocessor<PointT>::setSmoothingKernel(int size) {
  editSettings([&](RangeImageSettings& s) { s.smoothing = size; });
}

template <typename PointT>
void RangeImagePreprocessor<PointT>::setSensorMount(const SensorMount& mount) {
  mount.validate();
  mount_ = mount;
}

template <typename PointT>
void RangeImagePreprocessor<PointT>::applyFilter(PointCloud& output) {
  num_mixed_ = num_masked_ = 0;
  output.clear();
  output.header = input_->header;
  if (input_->height <= 1 || input_->empty() ||
      input_->size() != std::size_t(input_->width) * input_->height) {
    PCL_ERROR(
        "[pcl_terrain::%s::filter] the input cloud must be organised (height > 1), got %u x %u\n",
        getClassName().c_str(), input_->width, input_->height);
    output.width = output.height = 0;
    return;
  }
  const int W = static_cast<int>(input_->width), H = static_cast<int>(input_->height);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  // Range per pixel, NaN where invalid or masked.
  std::vector<float> r(static_cast<std::size_t>(W) * H, nan);
  for (int v = 0; v < H; ++v)
    for (int u = 0; u < W; ++u) {
      const PointT& p = (*input_)[v * W + u];
      if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z))
        r[v * W + u] = std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z);
    }
  for (const PixelRect& m : settings_.masks)
    for (int v = std::max(0, m.row); v < std::min(H, m.row + m.height); ++v)
      for (int u = std::max(0, m.col); u < std::min(W, m.col + m.width); ++u)
        if (std::isfinite(r[v * W + u])) {
          r[v * W + u] = nan;
          ++num_masked_;
        }

  const double jump_abs = settings_.jump_absolute, jump_rel = settings_.jump_relative;
  auto jump = [=](float range) { return static_cast<float>(jump_abs + jump_rel * range); };
  auto at = [&](const std::vector<float>& img, int u, int v) {
    return (u < 0 || v < 0 || u >= W || v >= H) ? nan : img[v * W + u];
  };
  // Mixed ("smeared") pixels lie between the foreground and background across a jump.
  std::vector<float> clean = r;
  for (int v = 0; v < H; ++v)
    for (int u = 0; u < W; ++u) {
      const float rc = r[v * W + u];
      if (!std::isfinite(rc)) continue;
      const float j = jump(rc), margin = static_cast<float>(settings_.mixed_margin) * j;
      auto between = [&](float a, float b) {
        if (!std::isfinite(a) || !std::isfinite(b) || std::abs(a - b) <= j) return false;
        const float lo = std::min(a, b), hi = std::max(a, b);
        return rc > lo + margin && rc < hi - margin;
      };
      if (between(at(r, u - 1, v), at(r, u + 1, v)) || between(at(r, u, v - 1), at(r, u, v + 1)) ||
          between(at(r, u - 1, v - 1), at(r, u + 1, v + 1)) ||
          between(at(r, u + 1, v - 1), at(r, u - 1, v + 1))) {
        clean[v * W + u] = nan;
        ++num_mixed_;
      }
    }
  // Edge-preserving mean: only neighbours on the same surface (within the jump) take part.
  std::vector<float> smooth = clean;
  const int k = settings_.smoothing / 2;
  if (k > 0)
    for (int v = 0; v < H; ++v)
      for (int u = 0; u < W; ++u) {
        const float rc = clean[v * W + u];
        if (!std::isfinite(rc)) continue;
        const float j = jump(rc);
        double sum = 0.0;
        int n = 0;
        for (int dv = -k; dv <= k; ++dv)
          for (int du = -k; du <= k; ++du) {
            const float rn = at(clean, u + du, v + dv);
            if (std::isfinite(rn) && std::abs(rn - rc) <= j) {
              sum += rn;
              ++n;
            }
          }
        smooth[v * W + u] = static_cast<float>(sum / n);
      }

  const Eigen::Affine3f robot_from_sensor(mount_.robotFromSensor().matrix().cast<float>());
  output.points.resize(input_->size());
  output.width = input_->width;
  output.height = input_->height;
  output.is_dense = false;
  for (std::size_t i = 0; i < output.size(); ++i) {
    PointT p = (*input_)[i];
    if (!std::isfinite(smooth[i])) {
      p.x = p.y = p.z = nan;
    } else {
      const Eigen::Vector3f ray = Eigen::Vector3f(p.x, p.y, p.z) * (smooth[i] / r[i]);
      const Eigen::Vector3f q = robot_from_sensor * ray;
      p.x = q.x();
      p.y = q.y();
      p.z = q.z();
    }
    output[i] = p;
  }
}

}  // namespace pcl_terrain
