#pragma once
// pcl_terrain_ground --dtm: the ground points' DTM (pcl_terrain/ground/dtm_raster.h) as a GeoTIFF.
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>

#include <string>

namespace pcl_terrain::apps {

/// \brief Writes \a output (atomically): one Float32 band "ground_height" [m], north up, at
/// \a resolution [m], NaN nodata where no ground point is within 3 cells, in the input's
/// coordinates (cloud + offset, double) and \a crs (io::LasFile::crs() of a LAS input; "" none).
/// \param[in] ground indices of the ground points in \a cloud
/// \return false with the reason (no ground, a raster too large, GDAL's error)
bool writeDtm(const std::string& crs, const std::string& output,
              const pcl::PointCloud<pcl::PointXYZ>& cloud, const Eigen::Vector3d& offset,
              const pcl::Indices& ground, double resolution, std::string& error);

}  // namespace pcl_terrain::apps
