// GeoTIFF DEMs through GDAL (optional: without GDAL a clear error, never a silent skip).
#include <pcl_terrain/sim/dem_io.h>

#ifdef PCL_TERRAIN_HAVE_GDAL
#include <pcl_terrain/common/gdal_errors.h>

#include <algorithm>
#include <cmath>
#include <vector>
#endif

namespace pcl_terrain::sim {

#ifndef PCL_TERRAIN_HAVE_GDAL

bool demGeoTiffSupported() {
  return false;
}

bool detail::loadDemGeoTiff(const std::string&, HeightField&, std::string& error) {
  error =
      "GeoTIFF DEM: pcl_terrain was built without GDAL (install libgdal-dev and reconfigure, "
      "or give the heights as .npy with --dem-resolution)";
  return false;
}

#else

namespace {

using io::detail::GdalApi;
using io::detail::gdalError;

// Closes the dataset and restores the error handler on every return path (members are destroyed
// after the destructor's body: the dataset closes while GDAL's errors are still kept quiet).
struct Dataset {
  explicit Dataset(const GdalApi& api) : gdal(api), quiet(api) {}
  const GdalApi& gdal;
  io::detail::QuietGdalErrors quiet;
  GDALDatasetH h = nullptr;
  ~Dataset() {
    if (h) gdal.GDALClose(h);
  }
};

}  // namespace

bool demGeoTiffSupported() {
  return true;
}

bool detail::loadDemGeoTiff(const std::string& path, HeightField& f, std::string& error) {
  const GdalApi* api = io::detail::gdalApi(error);
  if (!api) return false;
  const GdalApi& gdal = *api;
  Dataset ds(gdal);
  gdal.CPLErrorReset();
  const char* const drivers[] = {"GTiff", nullptr};
  ds.h =
      gdal.GDALOpenEx(path.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY, drivers, nullptr, nullptr);
  if (!ds.h) {
    error = gdalError(gdal, "not a readable GeoTIFF");
    return false;
  }
  const int cols = gdal.GDALGetRasterXSize(ds.h), rows = gdal.GDALGetRasterYSize(ds.h);
  if (gdal.GDALGetRasterCount(ds.h) < 1) {
    error = "GeoTIFF has no raster band";
    return false;
  }
  std::string why;
  if (!demSizeFits(cols, rows, why)) {  // from the header, before any row is read
    error = "GeoTIFF size " + why;
    return false;
  }
  double gt[6] = {0, 1, 0, 0, 0, -1};
  if (gdal.GDALGetGeoTransform(ds.h, gt) != CE_None) {
    error = "GeoTIFF has no geotransform (no pixel size, no tie point)";
    return false;
  }
  if (gt[2] != 0.0 || gt[4] != 0.0) {
    error = "GeoTIFF geotransform is rotated or sheared (terms " + std::to_string(gt[2]) + ", " +
            std::to_string(gt[4]) + "): only north-up grids are supported";
    return false;
  }
  const double res = std::abs(gt[1]);
  if (!(res > 0.0) || std::abs(std::abs(gt[5]) - res) > 1e-9 * res) {
    error = "GeoTIFF pixels are not square (" + std::to_string(gt[1]) + " x " +
            std::to_string(gt[5]) + " m)";
    return false;
  }
  GDALRasterBandH band = gdal.GDALGetRasterBand(ds.h, 1);
  int has_nodata = 0;
  const double nodata = gdal.GDALGetRasterNoDataValue(band, &has_nodata);
  std::vector<double> row_values(static_cast<std::size_t>(cols));
  f = HeightField();
  f.nx = cols;
  f.ny = rows;
  f.resolution = res;
  // Node = pixel centre; i grows with x and j with y whatever the signs of the pixel size.
  const double x_first = gt[0] + 0.5 * gt[1], y_first = gt[3] + 0.5 * gt[5];
  f.origin.x() = gt[1] > 0 ? x_first : x_first + (cols - 1) * gt[1];
  f.origin.y() = gt[5] > 0 ? y_first : y_first + (rows - 1) * gt[5];
  // The heights grow row by row as GDAL delivers them (file order, flipped at the end), never from
  // the header's size up front: a 310-byte TIFF claiming 12291 x 11626 pixels made this a 571 MB
  // allocation before GDAL could say that the file holds no such rows (fuzz_dem, session 14).
  const std::size_t width = static_cast<std::size_t>(cols);
  for (int r = 0; r < rows; ++r) {
    gdal.CPLErrorReset();
    if (gdal.GDALRasterIO(band, GF_Read, 0, r, cols, 1, row_values.data(), cols, 1, GDT_Float64, 0,
                          0) != CE_None) {
      error = gdalError(gdal, "cannot read GeoTIFF row " + std::to_string(r) +
                                  " (the file is shorter or other than its header says)");
      f.heights = std::vector<float>();
      return false;
    }
    const std::size_t row_start = f.heights.size();
    f.heights.resize(row_start + width);
    for (int c = 0; c < cols; ++c) {
      const int i = gt[1] > 0 ? c : cols - 1 - c;
      double v = row_values[static_cast<std::size_t>(c)];
      if (has_nodata && (v == nodata || (std::isnan(nodata) && std::isnan(v)))) {
        v = std::numeric_limits<double>::quiet_NaN();
      } else if (!std::isfinite(v)) {
        error = std::string(std::isnan(v) ? "NaN" : "infinite") + " height at row " +
                std::to_string(r) + ", column " + std::to_string(c) + " that is not the nodata " +
                (has_nodata ? "value " + std::to_string(nodata) : "value (the file sets none)");
        f.heights = std::vector<float>();
        return false;
      }
      f.heights[row_start + static_cast<std::size_t>(i)] = static_cast<float>(v);
    }
  }
  // File row r is node row j = rows - 1 - r when the pixel height is negative (north-up).
  if (!(gt[5] > 0))
    for (std::size_t a = 0, b = static_cast<std::size_t>(rows) - 1; a < b; ++a, --b)
      std::swap_ranges(f.heights.begin() + static_cast<std::ptrdiff_t>(a * width),
                       f.heights.begin() + static_cast<std::ptrdiff_t>((a + 1) * width),
                       f.heights.begin() + static_cast<std::ptrdiff_t>(b * width));
  return true;
}

#endif

}  // namespace pcl_terrain::sim
