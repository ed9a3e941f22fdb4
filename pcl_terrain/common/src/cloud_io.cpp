/// \file cloud_io.cpp
/// \brief loadCloud(): dispatch by extension, PCD loading (our header check and body reader), blob
/// conversion.

#include "pcl_terrain/common/cloud_io.h"

#include <pcl_terrain/common/las_file.h>

#include "io_detail.h"

#include <pcl/PCLPointField.h>
#include <pcl/common/io.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>

namespace pcl_terrain {
namespace io {
namespace detail {

bool blobToXYZ(const pcl::PCLPointCloud2& blob, pcl::PointCloud<pcl::PointXYZ>& cloud,
               std::string& error, Eigen::Vector3d* offset) {
  const std::uint64_t n = static_cast<std::uint64_t>(blob.width) * blob.height;
  if (blob.data.size() < n * blob.point_step) {
    error = "PCL returned " + std::to_string(blob.data.size()) + " data bytes for " +
            std::to_string(n) + " points";
    return false;
  }
  const pcl::PCLPointField* axes[3] = {nullptr, nullptr, nullptr};
  const char* names[3] = {"x", "y", "z"};
  for (int a = 0; a < 3; ++a) {
    const int idx = pcl::getFieldIndex(blob, names[a]);
    if (idx < 0) {
      std::string fields;
      for (const auto& f : blob.fields) fields += (fields.empty() ? "" : " ") + f.name;
      error = "no x/y/z fields (fields: " + fields + ")";
      return false;
    }
    axes[a] = &blob.fields[static_cast<std::size_t>(idx)];
    const bool f32 = axes[a]->datatype == pcl::PCLPointField::FLOAT32;
    const bool f64 = axes[a]->datatype == pcl::PCLPointField::FLOAT64;
    if ((!f32 && !f64) || axes[a]->offset + (f32 ? 4u : 8u) > blob.point_step) {
      error = std::string("field ") + names[a] + " is not float32/float64";
      return false;
    }
  }
  const auto get = [&](std::size_t i, double* v) {
    const std::uint8_t* p = blob.data.data() + i * blob.point_step;
    for (int a = 0; a < 3; ++a) {
      if (axes[a]->datatype == pcl::PCLPointField::FLOAT32) {
        float f;
        std::memcpy(&f, p + axes[a]->offset, 4);
        v[a] = f;
      } else {
        std::memcpy(&v[a], p + axes[a]->offset, 8);
      }
    }
  };
  storeXYZ(static_cast<std::size_t>(n), get, cloud, offset);
  // resize() made it unorganised; restore the file's organisation.
  cloud.width = blob.width;
  cloud.height = blob.height;
  return true;
}

namespace {

bool loadPcd(const std::string& path, pcl::PointCloud<pcl::PointXYZ>& cloud, std::string& error,
             Eigen::Vector3d* offset) {
  PcdHeader header;
  if (!parsePcdHeader(path, header, error)) return false;
  if (header.points == 0) {
    // Nothing to read; keep the organisation the header gives.
    cloud.clear();
    cloud.width = static_cast<std::uint32_t>(header.width);
    cloud.height = static_cast<std::uint32_t>(header.height);
    return true;
  }
  pcl::PCLPointCloud2 blob;
  if (!readPcdBody(path, header, blob, error)) return false;
  if (!blobToXYZ(blob, cloud, error, offset)) return false;
  const double* v = header.viewpoint;
  cloud.sensor_origin_ = Eigen::Vector4f(static_cast<float>(v[0]), static_cast<float>(v[1]),
                                         static_cast<float>(v[2]), 0.0f);
  cloud.sensor_orientation_ =
      Eigen::Quaternionf(static_cast<float>(v[3]), static_cast<float>(v[4]),
                         static_cast<float>(v[5]), static_cast<float>(v[6]));
  return true;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace
}  // namespace detail

bool loadCloud(const std::string& path, pcl::PointCloud<pcl::PointXYZ>& cloud, std::string& error) {
  return loadCloud(path, cloud, error, nullptr);
}

namespace {

// loadCloud() with, for a LAS input, the file read kept in *las (when las is given).
bool loadAnyCloud(const std::string& path, pcl::PointCloud<pcl::PointXYZ>& cloud,
                  std::string& error, Eigen::Vector3d* offset, LasFile* las) {
  using namespace detail;
  cloud.clear();
  if (offset) offset->setZero();
  error.clear();
  const std::string name = lower(std::filesystem::path(path).filename().string());
  bool ok = false;
  try {
    std::uint64_t size = 0;
    // Existence first: "file not found" beats "unsupported extension" for a mistyped path.
    if (!regularFileSize(path, size, error)) return false;
    if (endsWith(name, ".pcd.bin")) {
      ok = loadFloatRecords(path, 5, "nuScenes .pcd.bin", cloud, error, offset);
    } else if (endsWith(name, ".pcd")) {
      ok = loadPcd(path, cloud, error, offset);
    } else if (endsWith(name, ".bin")) {
      ok = loadFloatRecords(path, 4, "KITTI .bin", cloud, error, offset);
    } else if (endsWith(name, ".ply")) {
      ok = loadPlyCloud(path, cloud, error, offset);
    } else if (endsWith(name, ".npy")) {
      ok = loadNpyCloud(path, cloud, error, offset);
    } else if (endsWith(name, ".las") || endsWith(name, ".laz")) {
      ok = loadLasCloud(path, cloud, error, offset, las);  // readLas() refuses .laz, saying why
    } else {
      const std::string ext = std::filesystem::path(name).extension().string();
      error = ext.empty() ? "no file extension (need .pcd, .ply, .bin, .pcd.bin, .npy or .las)"
                          : "unsupported extension '" + ext + "'";
    }
  } catch (const std::bad_alloc&) {
    error = "out of memory";
  } catch (const std::exception& e) {
    error = std::string("read failed: ") + e.what();
  }
  if (!ok) cloud.clear();
  return ok;
}

}  // namespace

bool loadCloud(const std::string& path, pcl::PointCloud<pcl::PointXYZ>& cloud, std::string& error,
               Eigen::Vector3d* offset) {
  return loadAnyCloud(path, cloud, error, offset, nullptr);
}

namespace {

// loadCheckedCloud()'s checks on a loaded cloud.
bool checkLoadedCloud(pcl::PointCloud<pcl::PointXYZ>& cloud, const Eigen::Vector3d& offset,
                      std::string& error) {
  CoordinateRange
      world;  // the file's own coordinates: a re-centred cloud may still lie beyond the Earth
  for (std::size_t i = 0; i < cloud.size(); ++i)
    world.add(i, cloud[i].x + offset.x(), cloud[i].y + offset.y(), cloud[i].z + offset.z());
  std::string reason;
  // No finite point is not refused here: like one return repeated, it is insufficient data, said
  // by the compute path (degenerate_cloud.h), the same in every tool.
  if (world.absurd(reason))
    error = "absurd coordinates: " + reason;
  else if (cloud.empty())
    error = "empty cloud (0 points)";
  if (!error.empty()) cloud.clear();
  return error.empty();
}

}  // namespace

bool loadCheckedCloud(const std::string& path, pcl::PointCloud<pcl::PointXYZ>& cloud,
                      Eigen::Vector3d& offset, std::string& error) {
  return loadAnyCloud(path, cloud, error, &offset, nullptr) &&
         checkLoadedCloud(cloud, offset, error);
}

bool loadCheckedCloud(const std::string& path, pcl::PointCloud<pcl::PointXYZ>& cloud,
                      Eigen::Vector3d& offset, std::string& error, LasFile& las) {
  las = LasFile();
  if (!loadAnyCloud(path, cloud, error, &offset, &las) || !checkLoadedCloud(cloud, offset, error)) {
    las = LasFile();
    return false;
  }
  return true;
}

bool loadFrameCloud(const std::string& path, pcl::PointCloud<pcl::PointXYZ>& cloud,
                    std::string& error) {
  if (!loadCloud(path, cloud, error)) return false;
  std::string absurd;
  if (!hasAbsurdCoordinates(cloud, kAbsurdCoordinate, absurd)) return true;
  error = "absurd coordinates: " + absurd;
  cloud.clear();
  return false;
}

bool hasAbsurdCoordinates(const pcl::PointCloud<pcl::PointXYZ>& cloud, double limit_m,
                          std::string& reason) {
  reason.clear();
  const char* names[3] = {"x", "y", "z"};
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const float v[3] = {cloud[i].x, cloud[i].y, cloud[i].z};
    for (int a = 0; a < 3; ++a) {
      if (std::isnan(v[a])) continue;
      if (std::isinf(v[a])) {
        reason = "point " + std::to_string(i) + " has an infinite " + names[a];
        return true;
      }
      if (std::fabs(v[a]) > limit_m) {
        char buf[128];
        std::snprintf(buf, sizeof(buf), "point %zu has |%s| = %.3g m (limit %.3g m)", i, names[a],
                      std::fabs(static_cast<double>(v[a])), limit_m);
        reason = buf;
        return true;
      }
    }
  }
  return false;
}

}  // namespace io
}  // namespace pcl_terrain
