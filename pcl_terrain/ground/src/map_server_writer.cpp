/// \file map_server_writer.cpp
/// \brief ROS map_server's occupancy format: an 8-bit PGM and its YAML.

#include "pcl_terrain/ground/map_writers.h"

#include <pcl_terrain/common/atomic_write.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace pcl_terrain {

std::vector<float> northUpLayer(const TraversabilityMap& map, MapLayer layer) {
  const int w = map.cols(), h = map.rows();
  std::vector<float> out(static_cast<std::size_t>(w) * h);
  const float* data = map.layer(layer);
  for (int row = 0; row < h; ++row) {
    float* dst = out.data() + static_cast<std::size_t>(h - 1 - row) * w;
    for (int col = 0; col < w; ++col) dst[col] = data[map.storageIndex(col, row)];
  }
  return out;
}

bool writeMapServer(const TraversabilityMap& map, const std::string& pgm_path,
                    const std::string& yaml_path, const OccupancyExport& occupancy,
                    std::string& error) {
  const std::vector<float> cost = northUpLayer(map, MapLayer::Cost);
  std::string pixels(cost.size(), '\0');
  for (std::size_t i = 0; i < cost.size(); ++i) {
    const float c = cost[i];
    // map_server: p = (255 - pixel) / 255; 205 gives p = 0.196078, just above free_thresh 0.196.
    pixels[i] = static_cast<char>(std::isnan(c) ? 205 : c >= occupancy.occupied_cost ? 0 : 254);
  }
  std::ostringstream pgm;
  pgm << "P5\n# pcl_terrain TraversabilityMap cost, " << map.resolution() << " m/pixel\n"
      << map.cols() << " " << map.rows() << "\n255\n";
  if (!io::writeTextAtomically(pgm_path, pgm.str() + pixels, error)) {
    error = "cannot write " + pgm_path + ": " + error;
    return false;
  }
  std::ostringstream yaml;
  yaml.precision(10);
  yaml << "image: " << std::filesystem::path(pgm_path).filename().string() << "\n"
       << "mode: trinary\n"
       << "resolution: " << map.resolution() << "\n"
       << "origin: [" << map.originX() << ", " << map.originY() << ", 0.0]\n"
       << "negate: 0\n"
       << "occupied_thresh: " << occupancy.occupied_thresh << "\n"
       << "free_thresh: " << occupancy.free_thresh << "\n";
  if (!io::writeTextAtomically(yaml_path, yaml.str(), error)) {
    error = "cannot write " + yaml_path + ": " + error;
    return false;
  }
  return true;
}

}  // namespace pcl_terrain
