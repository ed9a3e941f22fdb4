#pragma once
/// \file dem_io.h
/// \brief Reading a DEM into a HeightField: NumPy .npy grids, and GeoTIFF through the optional
/// GDAL.

#include <pcl_terrain/sim/height_field.h>

#include <string>

namespace pcl_terrain::sim {

/// \brief Whether this build reads GeoTIFF (GDAL was found when it was configured).
bool demGeoTiffSupported();

/// \brief Loads a DEM and checks it (HeightField::finalize()).
///
/// - `.npy`: a 2-D float32/float64 grid, row j = y = j * resolution, column i = x = i * resolution
///   (node (0, 0) at the origin), NaN = nodata; `npy_resolution` [m] is the node spacing.
/// - `.tif` / `.tiff`: GeoTIFF through GDAL, band 1; the geotransform gives the origin and the
///   resolution (node = pixel centre, rows flipped so that j grows with y), values equal to the
///   band's nodata become NaN. Rotated or sheared geotransforms and non-square pixels are refused.
///
/// Refused with the reason: unknown extension, more than kMaxDemNodes per axis or
/// kMaxDemTotalNodes in all, resolution <= 0 or
/// > kMaxDemResolution, infinite heights, NaN where the file's nodata is another value, nodata
/// everywhere, and whatever GDAL reports for a file it cannot read (a TIFF whose header lies).
/// \return false with "<path>: <reason>" in \a error
bool loadDem(const std::string& path, double npy_resolution, HeightField& field,
             std::string& error);

namespace detail {
/// \brief The GeoTIFF half of loadDem() (dem_geotiff.cpp with GDAL; a "built without GDAL" error
/// without it); the reason without the path.
bool loadDemGeoTiff(const std::string& path, HeightField& field, std::string& error);
}  // namespace detail

}  // namespace pcl_terrain::sim
