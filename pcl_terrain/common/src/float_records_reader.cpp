/// \file float_records_reader.cpp
/// \brief Headerless float32 record files: KITTI Velodyne .bin (x y z i) and nuScenes .pcd.bin (x y
/// z i ring).

#include "io_detail.h"
#include "pcl_terrain/common/cloud_io.h"

#include <cmath>
#include <cstring>
#include <fstream>

namespace pcl_terrain {
namespace io {
namespace detail {

// The memcpy below takes the file's little-endian floats as they are.
static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__,
              "float record reader assumes a little-endian host");

bool loadFloatRecords(const std::string& path, std::size_t floats_per_point,
                      const char* format_name, pcl::PointCloud<pcl::PointXYZ>& cloud,
                      std::string& error, Eigen::Vector3d* offset) {
  std::uint64_t size = 0;
  if (!regularFileSize(path, size, error)) return false;
  if (size == 0) {
    error = "empty file";
    return false;
  }
  const std::uint64_t record = floats_per_point * sizeof(float);
  if (size % record != 0) {
    error = "size " + std::to_string(size) + " bytes is not a multiple of " +
            std::to_string(record) + " (" + format_name + ": " + std::to_string(floats_per_point) +
            " float32 per point)";
    return false;
  }
  const std::uint64_t n = size / record;
  // One sensor sweep per file: a bound by what such a file can hold, checked before allocation
  // (issue 30: 3 GB of zeros was 187 M points at the origin).
  if (n > kMaxSweepPoints) {
    error = "file of " + std::to_string(n) + " records (" + format_name +
            ": one sensor sweep) is more than the limit of " + std::to_string(kMaxSweepPoints) +
            " points";
    return false;
  }
  std::vector<float> raw(static_cast<std::size_t>(n * floats_per_point));
  std::ifstream in(path, std::ios::binary);
  in.read(reinterpret_cast<char*>(raw.data()), static_cast<std::streamsize>(size));
  if (!in || static_cast<std::uint64_t>(in.gcount()) != size) {
    error = "read error";
    return false;
  }
  const auto get = [&](std::size_t i, double* v) {
    const float* r = raw.data() + i * floats_per_point;
    v[0] = r[0];
    v[1] = r[1];
    v[2] = r[2];
  };
  storeXYZ(static_cast<std::size_t>(n), get, cloud, offset);
  cloud.width = static_cast<std::uint32_t>(n);
  cloud.height = 1;
  return true;
}

}  // namespace detail
}  // namespace io
}  // namespace pcl_terrain
