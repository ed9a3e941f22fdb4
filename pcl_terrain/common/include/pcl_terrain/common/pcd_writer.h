#pragma once
/// \file pcd_writer.h
/// \brief Writes PCD v0.7 files (binary and binary_compressed) without pcl_io.
///
/// Why our own: Debian's libpcl_io links VTK, OpenNI, libusb and libpcap, 150 shared libraries
/// that every tool loaded at start-up (100-120 ms CPU for `--version`, issue 28) to call one
/// writer. The files are the ones pcl::PCDWriter's templated writers produce: PCL's header, the
/// named fields packed (no "_" padding), binary_compressed as PCL lays it out (field-major, LZF),
/// so pcl::io::loadPCDFile and our loadCloud() read them back to the same points.

#include <pcl/PCLPointCloud2.h>
#include <pcl/conversions.h>
#include <pcl/point_cloud.h>

#include <Eigen/Geometry>

#include <cstdint>
#include <string>
#include <vector>

namespace pcl_terrain {
namespace io {

/// \brief How the data section of a PCD file is stored.
enum class PcdData {
  Binary,            ///< points one after another, fields packed
  BinaryCompressed,  ///< each field's values together, LZF-compressed (smaller, slower)
};

/// \brief The PCD v0.7 header up to and including its DATA line, as pcl::PCDWriter writes it.
/// \param[in] fields the point fields; "_" (padding) fields are left out, as PCL does
/// \param[in] width points per row; \param[in] height rows (1: unorganised)
/// \param[in] origin sensor origin [m]; \param[in] orientation sensor orientation
/// \param[in] data how the data section is stored
std::string pcdHeader(const std::vector<pcl::PCLPointField>& fields, std::uint32_t width,
                      std::uint32_t height, const Eigen::Vector4f& origin,
                      const Eigen::Quaternionf& orientation, PcdData data);

/// \brief The whole PCD file of \a cloud (header and data) as bytes.
/// \return false with the reason in \a error when a field lies outside the point or the data are
///         too large for binary_compressed's 32-bit sizes
bool pcdBytes(const pcl::PCLPointCloud2& cloud, const Eigen::Vector4f& origin,
              const Eigen::Quaternionf& orientation, PcdData data, std::string& bytes,
              std::string& error);

/// \brief Saves \a cloud as a PCD file through writeFileAtomically(): \a path holds either its
///        old content or the whole new file.
/// \return false with the reason in \a error; \a path is then left as it was
bool savePcdAtomically(const std::string& path, const pcl::PCLPointCloud2& cloud,
                       const Eigen::Vector4f& origin, const Eigen::Quaternionf& orientation,
                       PcdData data, std::string& error);

/// \brief Saves a typed cloud (any PCL point type) as a PCD file, atomically, with the cloud's
///        own sensor origin and orientation.
template <typename PointT>
bool savePcdAtomically(const std::string& path, const pcl::PointCloud<PointT>& cloud, PcdData data,
                       std::string& error) {
  pcl::PCLPointCloud2 blob;
  pcl::toPCLPointCloud2(cloud, blob);
  return savePcdAtomically(path, blob, cloud.sensor_origin_, cloud.sensor_orientation_, data,
                           error);
}

}  // namespace io
}  // namespace pcl_terrain
