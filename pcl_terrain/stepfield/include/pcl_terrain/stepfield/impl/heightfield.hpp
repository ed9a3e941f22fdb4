#pragma once
/// \file heightfield.hpp
/// \brief Template body of Heightfield::compute.

#include <pcl_terrain/stepfield/heightfield.h>

#include <pcl/console/print.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace pcl_terrain {

template <typename PointT>
bool Heightfield::compute(const pcl::PointCloud<PointT>& cloud, const pcl::Indices* indices) {
  clear();
  const std::size_t n = indices ? indices->size() : cloud.size();
  auto at = [&](std::size_t k) -> int { return indices ? (*indices)[k] : static_cast<int>(k); };
  auto finite = [](const PointT& p) {
    return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
  };
  double min_x = origin_x_, min_y = origin_y_;
  double max_x = origin_x_ + size_x_, max_y = origin_y_ + size_y_;
  if (auto_extent_) {
    min_x = min_y = std::numeric_limits<double>::infinity();
    max_x = max_y = -std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < n; ++k) {
      const int i = at(k);
      if (i < 0 || static_cast<std::size_t>(i) >= cloud.size() || !finite(cloud[i])) continue;
      min_x = std::min<double>(min_x, cloud[i].x);
      max_x = std::max<double>(max_x, cloud[i].x);
      min_y = std::min<double>(min_y, cloud[i].y);
      max_y = std::max<double>(max_y, cloud[i].y);
    }
    if (!(min_x <= max_x)) {
      PCL_ERROR("[pcl_terrain::Heightfield::compute] no finite point in the cloud\n");
      return false;
    }
  }
  if (!allocate(min_x, min_y, max_x, max_y)) return false;

  point_cell_.assign(cloud.size(), -1);
  std::vector<double> sum(count_.size(), 0.0);
  for (std::size_t k = 0; k < n; ++k) {
    const int i = at(k);
    if (i < 0 || static_cast<std::size_t>(i) >= cloud.size() || !finite(cloud[i])) continue;
    int ix, iy;
    if (!cellOf(cloud[i].x, cloud[i].y, ix, iy)) continue;
    const std::size_t c = index(ix, iy);
    point_cell_[i] = static_cast<int>(c);
    if (count_[c]++ == 0) {
      max_[c] = min_[c] = cloud[i].z;
    } else {
      max_[c] = std::max(max_[c], cloud[i].z);
      min_[c] = std::min(min_[c], cloud[i].z);
    }
    sum[c] += cloud[i].z;
  }
  for (std::size_t c = 0; c < count_.size(); ++c) {
    if (count_[c] == 0) continue;
    ++num_observed_;
    mean_[c] = static_cast<float>(sum[c] / count_[c]);
    mid_[c] = 0.5f * (max_[c] + min_[c]);
  }
  if (num_observed_ == 0) {
    PCL_ERROR("[pcl_terrain::Heightfield::compute] no finite point falls inside the extent\n");
    clear();
    return false;
  }
  return true;
}

}  // namespace pcl_terrain
