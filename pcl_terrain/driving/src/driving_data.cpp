/// \file driving_data.cpp
/// \brief Finds the shipped driving data: an override, the install tree, then the source tree.

#include <pcl_terrain/driving/driving_data.h>

#include <cstdlib>
#include <filesystem>

namespace pcl_terrain {

std::string drivingDataPath(const std::string& file) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (const char* dir = std::getenv("PCL_TERRAIN_DRIVING_DATA")) {
    const fs::path p = fs::path(dir) / file;
    if (fs::is_regular_file(p, ec)) return p.string();
  }
  const fs::path installed = fs::path(PCL_TERRAIN_DRIVING_INSTALLED_DATA) / file;
  if (fs::is_regular_file(installed, ec)) return installed.string();
  // A build tree that was never installed still runs its tools and tests.
  const fs::path source = fs::path(PCL_TERRAIN_DRIVING_SOURCE_DATA) / file;
  if (fs::is_regular_file(source, ec)) return source.string();
  return installed.string();
}

}  // namespace pcl_terrain
