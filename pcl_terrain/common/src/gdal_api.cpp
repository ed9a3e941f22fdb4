/// \file gdal_api.cpp
/// \brief Loads GDAL's C functions on first use (see gdal_errors.h for why).

#include "pcl_terrain/common/gdal_errors.h"

#include <dlfcn.h>

#include <mutex>

namespace pcl_terrain::io::detail {

namespace {

struct LoadedGdal {
  GdalApi api;
  std::string error;  ///< empty when every function was found
};

LoadedGdal load() {
  LoadedGdal gdal;
  // The library this build was compiled against (its SONAME, from CMake): a different major
  // version may have other signatures.
  void* library = dlopen(PCL_TERRAIN_GDAL_SONAME, RTLD_NOW | RTLD_LOCAL);
  if (!library) {
    const char* why = dlerror();
    gdal.error = std::string("GDAL (" PCL_TERRAIN_GDAL_SONAME ") cannot be loaded: ") +
                 (why ? why : "unknown reason") + " (install the GDAL library, e.g. libgdal32)";
    return gdal;
  }
#define PCL_TERRAIN_GDAL_FUNCTION(name)                                             \
  gdal.api.name = reinterpret_cast<decltype(gdal.api.name)>(dlsym(library, #name)); \
  if (!gdal.api.name && gdal.error.empty())                                         \
    gdal.error = "GDAL (" PCL_TERRAIN_GDAL_SONAME ") has no function " #name;
#include "pcl_terrain/common/gdal_functions.def"
#undef PCL_TERRAIN_GDAL_FUNCTION
  if (gdal.error.empty()) gdal.api.GDALAllRegister();
  return gdal;  // the library stays loaded for the life of the process
}

}  // namespace

const GdalApi* gdalApi(std::string& error) {
  static std::once_flag once;
  static LoadedGdal gdal;
  std::call_once(once, [] { gdal = load(); });
  if (!gdal.error.empty()) {
    error = gdal.error;
    return nullptr;
  }
  return &gdal.api;
}

}  // namespace pcl_terrain::io::detail
