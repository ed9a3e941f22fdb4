#pragma once
/// \file map_writers.h
/// \brief A TraversabilityMap in the forms other programs read: ROS map_server's PGM + YAML, a PCD
/// of cells, a multi-band GeoTIFF (with GDAL). Every file is written atomically.

#include <pcl_terrain/ground/traversability_map.h>

#include <pcl/PCLPointCloud2.h>

#include <string>
#include <vector>

namespace pcl_terrain {

/// \brief How the cost becomes map_server's three states.
struct OccupancyExport {
  /// \brief Cells with cost >= this are occupied (pixel 0), known cells below it free (254),
  /// unknown cells 205: the values ROS's map_saver writes, read back by map_server with the
  /// thresholds below in trinary mode.
  double occupied_cost = 0.65;
  double occupied_thresh = 0.65;  ///< \brief written to the YAML (map_server's default)
  double free_thresh = 0.196;     ///< \brief written to the YAML (map_server's default)
};

/// \brief One layer in map order, north up (row 0 = the largest y), as images and GeoTIFFs store
/// rasters; cols() x rows() floats.
std::vector<float> northUpLayer(const TraversabilityMap& map, MapLayer layer);

/// \brief Writes \a pgm_path (binary P5, 8 bit) and \a yaml_path for ROS map_server (image, mode
/// trinary, resolution [m], origin [x, y, yaw] of the lower-left pixel in the map frame [m, rad],
/// negate 0, occupied_thresh, free_thresh). The YAML names the image by its file name, so keep
/// the two in one directory. \return false with the reason in \a error
bool writeMapServer(const TraversabilityMap& map, const std::string& pgm_path,
                    const std::string& yaml_path, const OccupancyExport& occupancy,
                    std::string& error);

/// \brief The map's known cells (any layer known) as a cloud: x, y (cell centre, map frame [m]),
/// z (elevation, NaN where unknown) and one float field per layer (kMapLayerNames).
pcl::PCLPointCloud2 mapToCloud(const TraversabilityMap& map);

/// \brief Saves mapToCloud() as a binary PCD. \return false with the reason in \a error
bool writeMapCellsPcd(const TraversabilityMap& map, const std::string& path, std::string& error);

/// \brief Writes every layer as one named Float32 band (kMapLayerNames), north up, with the map's
/// geotransform (pixel corners, map frame [m]), \a crs_wkt (empty: a local frame) and NaN as
/// nodata, through io::writeGeoTiff. \return false with the reason (also "built without GDAL")
bool writeMapGeoTiff(const TraversabilityMap& map, const std::string& path,
                     const std::string& crs_wkt, std::string& error);

}  // namespace pcl_terrain
