/// \file map_cells_writer.cpp
/// \brief The map as a PCD of cells and as a multi-band GeoTIFF.

#include "pcl_terrain/ground/map_writers.h"

#include <pcl_terrain/common/atomic_write.h>
#include <pcl_terrain/common/geotiff_writer.h>

#include <pcl_terrain/common/pcd_writer.h>

#include <cmath>
#include <cstring>
#include <limits>

namespace pcl_terrain {

pcl::PCLPointCloud2 mapToCloud(const TraversabilityMap& map) {
  pcl::PCLPointCloud2 cloud;
  std::vector<std::string> names = {"x", "y", "z"};
  for (const char* n : kMapLayerNames) names.emplace_back(n);
  for (std::size_t k = 0; k < names.size(); ++k) {
    pcl::PCLPointField f;
    f.name = names[k];
    f.offset = static_cast<std::uint32_t>(4 * k);
    f.datatype = pcl::PCLPointField::FLOAT32;
    f.count = 1;
    cloud.fields.push_back(f);
  }
  cloud.point_step = static_cast<std::uint32_t>(4 * names.size());
  std::vector<float> rec(names.size());
  for (int row = 0; row < map.rows(); ++row)
    for (int col = 0; col < map.cols(); ++col) {
      const long i = map.storageIndex(col, row);
      bool known = false;
      for (std::size_t l = 0; l < kMapLayerCount; ++l) {
        rec[3 + l] = map.layer(static_cast<MapLayer>(l))[i];
        known |= !std::isnan(rec[3 + l]);
      }
      if (!known) continue;
      const Eigen::Vector2d c = map.cellCentre(col, row);
      rec[0] = static_cast<float>(c.x());
      rec[1] = static_cast<float>(c.y());
      rec[2] = rec[3 + static_cast<std::size_t>(MapLayer::Elevation)];
      const std::size_t at = cloud.data.size();
      cloud.data.resize(at + cloud.point_step);
      std::memcpy(cloud.data.data() + at, rec.data(), cloud.point_step);
    }
  cloud.width = static_cast<std::uint32_t>(cloud.data.size() / cloud.point_step);
  cloud.height = 1;
  cloud.row_step = static_cast<std::uint32_t>(cloud.data.size());
  cloud.is_dense = false;
  return cloud;
}

bool writeMapCellsPcd(const TraversabilityMap& map, const std::string& path, std::string& error) {
  const pcl::PCLPointCloud2 cloud = mapToCloud(map);
  return io::savePcdAtomically(path, cloud, Eigen::Vector4f::Zero(), Eigen::Quaternionf::Identity(),
                               io::PcdData::Binary, error);
}

bool writeMapGeoTiff(const TraversabilityMap& map, const std::string& path,
                     const std::string& crs_wkt, std::string& error) {
  std::vector<std::vector<float>> rasters;
  std::vector<io::GeoTiffBand> bands;
  rasters.reserve(kMapLayerCount);
  for (std::size_t l = 0; l < kMapLayerCount; ++l) {
    rasters.push_back(northUpLayer(map, static_cast<MapLayer>(l)));
    bands.push_back({kMapLayerNames[l], rasters.back().data()});
  }
  const double r = map.resolution();
  // Pixel corners, north up: the first row's top edge is the window's largest y.
  const double gt[6] = {map.originX(), r, 0.0, map.originY() + map.rows() * r, 0.0, -r};
  return io::writeGeoTiff(path, bands, map.cols(), map.rows(), gt, crs_wkt,
                          std::numeric_limits<double>::quiet_NaN(), error);
}

}  // namespace pcl_terrain
