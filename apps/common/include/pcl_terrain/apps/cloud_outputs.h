#pragma once
/// \file cloud_outputs.h
/// \brief The per-point outputs every cloud tool writes (--labels, --split), in the input file's
/// own coordinates: one code path for pcl_terrain_classify and pcl_terrain_ground.
///
/// The loader re-centres georeferenced clouds (io::loadCheckedCloud: the bounding-box centre, whole
/// metres, subtracted in double); float32 holds UTM northings only to 0.5 m, so a re-centred
/// cloud's outputs carry x, y, z as float64 with the offset added back in double (a 0.001 m LAS
/// comes back to its 0.001 m; a float32 PCD to its own float32 values). A cloud that was not
/// re-centred keeps float32, which holds its coordinates (below 1e4 m) to 0.5 mm.

#include <pcl/PCLPointCloud2.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>

#include <string>

namespace pcl_terrain::apps {

/// \brief x, y, z of \a cloud at \a indices (all points, in order and layout, when null) plus a
/// uint32 "label" field when \a ground is given (1 at its indices, 0 elsewhere).
/// \param[in] offset what the loader subtracted [m]; non-zero: x, y, z are float64 world values
/// \param[in] ground sorted ascending indices of the ground points, or null for no label field
pcl::PCLPointCloud2 worldCloud(const pcl::PointCloud<pcl::PointXYZ>& cloud,
                               const Eigen::Vector3d& offset, const pcl::Indices* indices,
                               const pcl::Indices* ground);

/// \brief Writes DIR/<stem>.labels.pcd atomically: every point in the input's order and layout
/// with label 1 (ground / drivable) or 0, in the file's coordinates (worldCloud()).
/// \param[in] ground sorted ascending indices of the points labelled 1
/// \return false with the reason in \a error; \a path is then left as it was
bool saveLabelCloud(const std::string& path, const pcl::PointCloud<pcl::PointXYZ>& cloud,
                    const Eigen::Vector3d& offset, const pcl::Indices& ground, std::string& error);

/// \brief Writes \a ground_path (the points at \a ground) and \a nonground_path (the other finite
/// points), both in input order and the file's coordinates, as pcl_sac_segmentation_plane does.
/// \param[in] ground sorted ascending indices of the ground points
/// \return false with the reason in \a error (neither file is then claimed as written)
bool saveSplitClouds(const std::string& ground_path, const std::string& nonground_path,
                     const pcl::PointCloud<pcl::PointXYZ>& cloud, const Eigen::Vector3d& offset,
                     const pcl::Indices& ground, std::string& error);

/// \brief Saves a blob as a binary PCD (PCL's header, exactly the blob's bytes after it) in one
/// atomic write, with the sensor pose \a origin [m] and \a orientation in the header.
bool saveBlobAtomically(const std::string& path, const pcl::PCLPointCloud2& blob,
                        const Eigen::Vector4f& origin, const Eigen::Quaternionf& orientation,
                        std::string& error);

/// \brief saveBlobAtomically() with the sensor at the origin, unrotated.
inline bool saveBlobAtomically(const std::string& path, const pcl::PCLPointCloud2& blob,
                               std::string& error) {
  return saveBlobAtomically(path, blob, Eigen::Vector4f::Zero(), Eigen::Quaternionf::Identity(),
                            error);
}

}  // namespace pcl_terrain::apps
