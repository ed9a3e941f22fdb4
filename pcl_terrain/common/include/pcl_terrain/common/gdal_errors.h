#pragma once
/// \file gdal_errors.h
/// \brief Internal (namespace detail, not API): GDAL's errors as our messages, for the files that
/// link the optional GDAL (the GeoTIFF writer, the simulator's DEM reader). Include it only where
/// PCL_TERRAIN_HAVE_GDAL is defined.

#include <cpl_error.h>

#include <string>

namespace pcl_terrain::io::detail {

/// \brief \a what with GDAL's own message for the call that just failed, if it left one.
inline std::string gdalError(const std::string& what) {
  const char* msg = CPLGetLastErrorMsg();
  return what + (msg && *msg ? std::string(" (GDAL: ") + msg + ")" : std::string());
}

/// \brief While alive, GDAL's errors are kept for gdalError() instead of printed to stderr. GDAL's
/// handler stack is per thread, so concurrent users do not see each other's messages.
struct QuietGdalErrors {
  QuietGdalErrors() {
    CPLPushErrorHandler(CPLQuietErrorHandler);
    CPLErrorReset();
  }
  ~QuietGdalErrors() { CPLPopErrorHandler(); }
  QuietGdalErrors(const QuietGdalErrors&) = delete;
  QuietGdalErrors& operator=(const QuietGdalErrors&) = delete;
};

}  // namespace pcl_terrain::io::detail
