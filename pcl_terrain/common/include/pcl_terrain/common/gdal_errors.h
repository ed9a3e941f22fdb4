#pragma once
/// \file gdal_errors.h
/// \brief Internal (namespace detail, not API): GDAL's C functions, loaded on first use, and its
/// errors as our messages, for the files that use the optional GDAL (the GeoTIFF writer, the
/// simulator's DEM reader). Include it only where PCL_TERRAIN_HAVE_GDAL is defined.
///
/// Why loaded and not linked: libgdal brings some 110 shared libraries (PROJ, HDF5, Poppler,
/// curl, ...), and every tool that linked it paid for loading them at start-up (issue 28:
/// `--version` cost 100-120 ms CPU) though only --dtm, --map and --dem ever touch GDAL.

#include <cpl_conv.h>
#include <cpl_error.h>
#include <cpl_string.h>
#include <gdal.h>
#include <ogr_srs_api.h>

#include <string>

namespace pcl_terrain::io::detail {

/// \brief The GDAL C functions the toolkit calls, under their own names.
struct GdalApi {
#define PCL_TERRAIN_GDAL_FUNCTION(name) decltype(&::name) name = nullptr;
#include "gdal_functions.def"
#undef PCL_TERRAIN_GDAL_FUNCTION
};

/// \brief GDAL, loaded (and its drivers registered) on the first call; thread-safe.
/// \return nullptr with the reason (the library or a function that could not be found) in
///         \a error
const GdalApi* gdalApi(std::string& error);

/// \brief \a what with GDAL's own message for the call that just failed, if it left one.
inline std::string gdalError(const GdalApi& gdal, const std::string& what) {
  const char* msg = gdal.CPLGetLastErrorMsg();
  return what + (msg && *msg ? std::string(" (GDAL: ") + msg + ")" : std::string());
}

/// \brief While alive, GDAL's errors are kept for gdalError() instead of printed to stderr. GDAL's
/// handler stack is per thread, so concurrent users do not see each other's messages.
struct QuietGdalErrors {
  explicit QuietGdalErrors(const GdalApi& gdal) : gdal_(gdal) {
    gdal_.CPLPushErrorHandler(gdal_.CPLQuietErrorHandler);
    gdal_.CPLErrorReset();
  }
  ~QuietGdalErrors() { gdal_.CPLPopErrorHandler(); }
  QuietGdalErrors(const QuietGdalErrors&) = delete;
  QuietGdalErrors& operator=(const QuietGdalErrors&) = delete;

 private:
  const GdalApi& gdal_;
};

}  // namespace pcl_terrain::io::detail
