#include "pcl_terrain/apps/cloud_outputs.h"

#include <pcl_terrain/common/atomic_write.h>

#include <pcl_terrain/common/pcd_writer.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace pcl_terrain::apps {

namespace {
pcl::PCLPointField field(const char* name, std::uint32_t offset, std::uint8_t type) {
  pcl::PCLPointField f;
  f.name = name;
  f.offset = offset;
  f.datatype = type;
  f.count = 1;
  return f;
}

// The indices ascending (the filters give them so; a copy is sorted only if they are not).
const pcl::Indices& ascending(const pcl::Indices& indices, pcl::Indices& copy) {
  if (std::is_sorted(indices.begin(), indices.end())) return indices;
  copy = indices;
  std::sort(copy.begin(), copy.end());
  return copy;
}

template <typename T>
void put(std::uint8_t* at, T value) {
  std::memcpy(at, &value, sizeof(T));
}
}  // namespace

pcl::PCLPointCloud2 worldCloud(const pcl::PointCloud<pcl::PointXYZ>& cloud,
                               const Eigen::Vector3d& offset, const pcl::Indices* indices,
                               const pcl::Indices* ground) {
  using F = pcl::PCLPointField;
  const bool wide = !offset.isZero();
  const std::uint32_t coordinate = wide ? 8 : 4;
  pcl::PCLPointCloud2 blob;
  const std::uint8_t type = wide ? F::FLOAT64 : F::FLOAT32;
  blob.fields = {field("x", 0, type), field("y", coordinate, type),
                 field("z", 2 * coordinate, type)};
  blob.point_step = 3 * coordinate;
  if (ground) {
    blob.fields.push_back(field("label", blob.point_step, F::UINT32));
    blob.point_step += 4;
  }
  const std::size_t n = indices ? indices->size() : cloud.size();
  if (indices) {
    blob.width = static_cast<std::uint32_t>(n);
    blob.height = 1;
  } else {
    blob.width = cloud.width;
    blob.height = cloud.height;
    // PCL writes the pose of an organised cloud; the labels keep the input's.
  }
  blob.row_step = blob.point_step * blob.width;
  blob.data.resize(n * blob.point_step);
  blob.is_dense = true;
  std::size_t g = 0;  // walks the sorted ground indices alongside the points
  for (std::size_t j = 0; j < n; ++j) {
    const auto i = indices ? static_cast<std::size_t>((*indices)[j]) : j;
    const pcl::PointXYZ& p = cloud[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) blob.is_dense = false;
    std::uint8_t* at = blob.data.data() + j * blob.point_step;
    if (wide) {
      // The loader subtracted whole metres in double: adding them back in double is exact to the
      // float32 value of the re-centred coordinate (30 um at 500 m from the centre).
      put(at, static_cast<double>(p.x) + offset.x());
      put(at + 8, static_cast<double>(p.y) + offset.y());
      put(at + 16, static_cast<double>(p.z) + offset.z());
    } else {
      put(at, p.x);
      put(at + 4, p.y);
      put(at + 8, p.z);
    }
    if (ground) {
      while (g < ground->size() && static_cast<std::size_t>((*ground)[g]) < i) ++g;
      const bool on = g < ground->size() && static_cast<std::size_t>((*ground)[g]) == i;
      put(at + 3 * coordinate, static_cast<std::uint32_t>(on ? 1 : 0));
    }
  }
  return blob;
}

// Not PCL's PCLPointCloud2 writer: PCL 1.13's stretches its file a page beyond the data (zeros
// after the last point: 3,912 bytes on a 25,344-point frame), so its file is not the one its
// templated writer gives for the same points; ours is (pcd_writer.h).
bool saveBlobAtomically(const std::string& path, const pcl::PCLPointCloud2& blob,
                        const Eigen::Vector4f& origin, const Eigen::Quaternionf& orientation,
                        std::string& error) {
  return io::savePcdAtomically(path, blob, origin, orientation, io::PcdData::Binary, error);
}

bool saveLabelCloud(const std::string& path, const pcl::PointCloud<pcl::PointXYZ>& cloud,
                    const Eigen::Vector3d& offset, const pcl::Indices& ground, std::string& error) {
  pcl::Indices sorted;
  const pcl::PCLPointCloud2 blob = worldCloud(cloud, offset, nullptr, &ascending(ground, sorted));
  return saveBlobAtomically(path, blob, cloud.sensor_origin_, cloud.sensor_orientation_, error);
}

bool saveSplitClouds(const std::string& ground_path, const std::string& nonground_path,
                     const pcl::PointCloud<pcl::PointXYZ>& cloud, const Eigen::Vector3d& offset,
                     const pcl::Indices& unsorted_ground, std::string& error) {
  pcl::Indices sorted;
  const pcl::Indices& ground = ascending(unsorted_ground, sorted);
  pcl::Indices rest;
  rest.reserve(cloud.size() - std::min(cloud.size(), ground.size()));
  std::size_t g = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    while (g < ground.size() && static_cast<std::size_t>(ground[g]) < i) ++g;
    if (g < ground.size() && static_cast<std::size_t>(ground[g]) == i) continue;
    const pcl::PointXYZ& p = cloud[i];
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z))
      rest.push_back(static_cast<int>(i));
  }
  return saveBlobAtomically(ground_path, worldCloud(cloud, offset, &ground, nullptr), error) &&
         saveBlobAtomically(nonground_path, worldCloud(cloud, offset, &rest, nullptr), error);
}

}  // namespace pcl_terrain::apps
