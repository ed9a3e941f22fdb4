# Third-party dependencies, as Debian 12 ships them.
# Only the components we use are requested from PCL so that core targets do not drag VTK in.
find_package(PCL 1.13 REQUIRED COMPONENTS common io search kdtree sample_consensus segmentation filters features)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(TBB QUIET)
# FLANN's headers call LZ4 (its index serialisation); the hough module compiles PCL's KdTreeFLANN
# from those headers instead of loading libpcl_kdtree (see hough/src/terrain_feature_estimation.cpp).
find_library(PCL_TERRAIN_LZ4_LIBRARY NAMES lz4 REQUIRED)
# Optional: GeoTIFF DEMs in the simulator (pcl_terrain_simulate --dem file.tif).
find_package(GDAL QUIET)
if(GDAL_FOUND)
  # GDAL is loaded when a GeoTIFF is first read or written (gdal_errors.h), not linked: the
  # library this build compiles against is named by its SONAME.
  execute_process(COMMAND readelf -d ${GDAL_LIBRARY} OUTPUT_VARIABLE _gdal_dynamic ERROR_QUIET)
  string(REGEX MATCH "Library soname: \\[([^]]+)\\]" _gdal_soname_line "${_gdal_dynamic}")
  set(PCL_TERRAIN_GDAL_SONAME "${CMAKE_MATCH_1}")
  if(NOT PCL_TERRAIN_GDAL_SONAME)
    get_filename_component(PCL_TERRAIN_GDAL_SONAME ${GDAL_LIBRARY} NAME)
  endif()
  message(STATUS "GDAL ${GDAL_VERSION} found (${PCL_TERRAIN_GDAL_SONAME}, loaded on first use): GeoTIFFs are read and written")
else()
  message(STATUS "GDAL not found: GeoTIFF DEMs are refused (install libgdal-dev)")
endif()
