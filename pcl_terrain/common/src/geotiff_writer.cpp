/// \file geotiff_writer.cpp
/// \brief Multi-band Float32 GeoTIFFs through GDAL, atomically; without GDAL a clear refusal.

#include "pcl_terrain/common/geotiff_writer.h"

#include "pcl_terrain/common/atomic_write.h"

#ifdef PCL_TERRAIN_HAVE_GDAL
#include <pcl_terrain/common/gdal_errors.h>

#include <cmath>
#endif

namespace pcl_terrain {
namespace io {

#ifndef PCL_TERRAIN_HAVE_GDAL

bool geoTiffWriterAvailable() {
  return false;
}

bool writeGeoTiff(const std::string&, const std::vector<GeoTiffBand>&, int, int, const double[6],
                  const std::string&, double, std::string& error) {
  error = "GeoTIFF: pcl_terrain was built without GDAL (install libgdal-dev)";
  return false;
}

#else

namespace {

using detail::GdalApi;
using detail::gdalError;
using QuietGdal = detail::QuietGdalErrors;

bool checkArguments(const std::vector<GeoTiffBand>& bands, int width, int height,
                    const double gt[6], std::string& error) {
  if (bands.empty()) {
    error = "GeoTIFF: no bands to write";
    return false;
  }
  if (width < 1 || height < 1) {
    error = "GeoTIFF: raster size " + std::to_string(width) + " x " + std::to_string(height) +
            " is empty";
    return false;
  }
  for (const GeoTiffBand& b : bands)
    if (!b.data) {
      error = "GeoTIFF: band '" + b.name + "' has no data";
      return false;
    }
  for (int k = 0; k < 6; ++k)
    if (!std::isfinite(gt[k])) {
      error = "GeoTIFF: geotransform[" + std::to_string(k) + "] is not finite";
      return false;
    }
  return true;
}

bool writeDataset(const GdalApi& gdal, const std::string& tmp,
                  const std::vector<GeoTiffBand>& bands, int width, int height, const double gt[6],
                  const std::string& crs, double nodata, std::string& error) {
  GDALDriverH driver = gdal.GDALGetDriverByName("GTiff");
  if (!driver) {
    error = "GeoTIFF: GDAL has no GTiff driver";
    return false;
  }
  // Deflate with the floating-point predictor is lossless and halves typical height rasters;
  // tiles only pay off once a raster is larger than a strip buffer.
  char** options = nullptr;
  options = gdal.CSLSetNameValue(options, "COMPRESS", "DEFLATE");
  options = gdal.CSLSetNameValue(options, "PREDICTOR", "3");
  if (width >= 512 && height >= 512) options = gdal.CSLSetNameValue(options, "TILED", "YES");
  GDALDatasetH ds = gdal.GDALCreate(driver, tmp.c_str(), width, height,
                                    static_cast<int>(bands.size()), GDT_Float32, options);
  gdal.CSLDestroy(options);
  if (!ds) {
    error = gdalError(gdal, "GeoTIFF: cannot create '" + tmp + "'");
    return false;
  }
  bool ok = gdal.GDALSetGeoTransform(ds, const_cast<double*>(gt)) == CE_None;
  if (ok && !crs.empty()) {
    OGRSpatialReferenceH srs = gdal.OSRNewSpatialReference(nullptr);
    ok = gdal.OSRSetFromUserInput(srs, crs.c_str()) == OGRERR_NONE;
    char* wkt = nullptr;
    if (ok)
      ok = gdal.OSRExportToWkt(srs, &wkt) == OGRERR_NONE &&
           gdal.GDALSetProjection(ds, wkt) == CE_None;
    if (!ok) error = gdalError(gdal, "GeoTIFF: the CRS is not one GDAL understands");
    gdal.CPLFree(wkt);
    gdal.OSRDestroySpatialReference(srs);
  }
  for (std::size_t b = 0; ok && b < bands.size(); ++b) {
    GDALRasterBandH band = gdal.GDALGetRasterBand(ds, static_cast<int>(b) + 1);
    gdal.GDALSetDescription(band, bands[b].name.c_str());
    gdal.GDALSetRasterNoDataValue(band, nodata);
    std::vector<float> row;
    const float* pixels = bands[b].data;
    if (!std::isnan(nodata)) {  // NaN pixels become the finite nodata value
      row.assign(pixels, pixels + static_cast<std::size_t>(width) * height);
      for (float& v : row)
        if (std::isnan(v)) v = static_cast<float>(nodata);
      pixels = row.data();
    }
    ok = gdal.GDALRasterIO(band, GF_Write, 0, 0, width, height, const_cast<float*>(pixels), width,
                           height, GDT_Float32, 0, 0) == CE_None;
    if (!ok) error = gdalError(gdal, "GeoTIFF: cannot write band '" + bands[b].name + "'");
  }
  gdal.GDALClose(ds);  // flushes; a failure here shows as the last error
  if (ok && gdal.CPLGetLastErrorType() >= CE_Failure) {
    error = gdalError(gdal, "GeoTIFF: writing '" + tmp + "' failed");
    ok = false;
  }
  if (!ok && error.empty()) error = gdalError(gdal, "GeoTIFF: writing '" + tmp + "' failed");
  return ok;
}

}  // namespace

bool geoTiffWriterAvailable() {
  return true;
}

bool writeGeoTiff(const std::string& path, const std::vector<GeoTiffBand>& bands, int width,
                  int height, const double geotransform[6], const std::string& crs_wkt,
                  double nodata, std::string& error) {
  if (!checkArguments(bands, width, height, geotransform, error)) return false;
  const GdalApi* gdal = detail::gdalApi(error);
  if (!gdal) {
    error = "GeoTIFF: " + error;
    return false;
  }
  std::string why;  // writeFileAtomically replaces a failed writer's reason by its own
  if (writeFileAtomically(
          path,
          [&](const std::string& tmp) {
            QuietGdal quiet(*gdal);
            return writeDataset(*gdal, tmp, bands, width, height, geotransform, crs_wkt, nodata,
                                why);
          },
          error))
    return true;
  if (!why.empty()) error = why;
  return false;
}

#endif

}  // namespace io
}  // namespace pcl_terrain
