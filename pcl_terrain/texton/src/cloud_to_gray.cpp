#include <pcl_terrain/texton/cloud_to_gray.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace pcl_terrain::texton {

GrayImage cloudToGray(const pcl::PointCloud<pcl::PointXYZRGB>& cloud) {
  if (!cloud.isOrganized() || cloud.empty()) return {};
  GrayImage out(static_cast<int>(cloud.width), static_cast<int>(cloud.height));
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const auto& p = cloud[i];
    out.data[i] = (static_cast<float>(p.r) + p.g + p.b) / (3.0f * 255.0f);
  }
  return out;
}

GrayImage cloudToGray(const pcl::PointCloud<pcl::PointXYZI>& cloud) {
  if (!cloud.isOrganized() || cloud.empty()) return {};
  float lo = std::numeric_limits<float>::max(), hi = std::numeric_limits<float>::lowest();
  for (const auto& p : cloud)
    if (std::isfinite(p.intensity)) {
      lo = std::min(lo, p.intensity);
      hi = std::max(hi, p.intensity);
    }
  GrayImage out(static_cast<int>(cloud.width), static_cast<int>(cloud.height));
  const float range = hi > lo ? hi - lo : 1.0f;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const float v = cloud[i].intensity;
    out.data[i] = std::isfinite(v) ? (v - lo) / range : 0.0f;
  }
  return out;
}

}  // namespace pcl_terrain::texton
