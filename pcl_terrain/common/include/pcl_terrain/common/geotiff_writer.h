#pragma once
/// \file geotiff_writer.h
/// \brief A generic multi-band float GeoTIFF writer (through the optional GDAL dependency): one
/// named band per raster, a geotransform, a CRS and a nodata value, written atomically. Used by
/// the traversability map and the survey DTM; nothing in it knows what the bands mean.

#include <string>
#include <vector>

namespace pcl_terrain {
namespace io {

/// \brief One band of a GeoTIFF: its description (the name GDAL and QGIS show) and its pixels.
struct GeoTiffBand {
  std::string name;  ///< \brief band description, e.g. "elevation"
  /// \brief width x height floats, row-major, row 0 = first row of the file (north-up: the largest
  /// y) [band's unit]
  const float* data = nullptr;
};

/// \brief True when this build can write GeoTIFFs (GDAL was found at configure time).
bool geoTiffWriterAvailable();

/// \brief Writes \a bands as one Float32 GeoTIFF (deflate-compressed, tiled when large) through a
/// temporary and a rename (writeFileAtomically), so \a path holds the old file or the whole new
/// one. \param[in] path destination, conventionally *.tif \param[in] bands at least one; each
/// band's data holds width * height floats \param[in] width, height raster size [pixels], each at
/// least 1 \param[in] geotransform GDAL's affine: x = gt[0] + col * gt[1] + row * gt[2],
///            y = gt[3] + col * gt[4] + row * gt[5] (pixel corners) [CRS units, usually m]
/// \param[in] crs_wkt coordinate reference system as WKT (or anything OGR's SetFromUserInput takes,
///            e.g. "EPSG:32632"); empty: none (a local frame)
/// \param[in] nodata the value that means "unknown" in every band; NaN is allowed (GDAL's habit for
///            float rasters), finite values are written where a pixel is NaN too
/// \param[out] error why it failed
/// \return false with \a error set on bad arguments, on a GDAL failure, or when the build has no
///         GDAL ("built without GDAL (install libgdal-dev)"); \a path is then left as it was
bool writeGeoTiff(const std::string& path, const std::vector<GeoTiffBand>& bands, int width,
                  int height, const double geotransform[6], const std::string& crs_wkt,
                  double nodata, std::string& error);

}  // namespace io
}  // namespace pcl_terrain
