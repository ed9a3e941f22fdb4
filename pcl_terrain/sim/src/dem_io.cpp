// DEM files: the .npy grid and the dispatch by extension (GeoTIFF lives in dem_geotiff.cpp).
#include <pcl_terrain/common/cloud_io.h>
#include <pcl_terrain/sim/dem_io.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>

namespace pcl_terrain::sim {
namespace {

std::string lowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

bool loadNpyDem(const std::string& path, double resolution, HeightField& f, std::string& error) {
  if (!(resolution > 0.0) || !(resolution <= kMaxDemResolution)) {
    error = "a .npy DEM needs its resolution in (0, " + number(kMaxDemResolution) +
            "] m (--dem-resolution), got " + number(resolution);
    return false;
  }
  std::uint64_t rows = 0, cols = 0;
  std::vector<double> values;
  if (!io::loadNpyGrid(path, kMaxDemNodes, rows, cols, values, error)) return false;
  f = HeightField();
  f.nx = static_cast<int>(cols);
  f.ny = static_cast<int>(rows);
  f.resolution = resolution;
  f.heights.resize(values.size());
  for (std::size_t k = 0; k < values.size(); ++k) {
    if (std::isinf(values[k])) {
      error = "infinite height at row " + std::to_string(k / cols) + ", column " +
              std::to_string(k % cols) + " (nodata must be NaN)";
      return false;
    }
    f.heights[k] = static_cast<float>(values[k]);
  }
  return true;
}

}  // namespace

bool loadDem(const std::string& path, double npy_resolution, HeightField& field,
             std::string& error) {
  const std::string ext = lowerExtension(path);
  bool ok = false;
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
    error = "file not found";
  else if (!std::filesystem::is_regular_file(path, ec))
    error = "not a regular file";
  else if (ext == ".npy")
    ok = loadNpyDem(path, npy_resolution, field, error);
  else if (ext == ".tif" || ext == ".tiff")
    ok = detail::loadDemGeoTiff(path, field, error);
  else
    error = "unknown DEM format '" + ext + "' (need .npy or .tif/.tiff)";
  if (ok) ok = field.finalize(error);
  if (!ok) error = path + ": " + error;
  return ok;
}

}  // namespace pcl_terrain::sim
