# Third-party dependencies, as Debian 12 ships them.
# Only the components we use are requested from PCL so that core targets do not drag VTK in.
find_package(PCL 1.13 REQUIRED COMPONENTS common io search kdtree sample_consensus segmentation filters features)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(TBB QUIET)
# Optional: GeoTIFF DEMs in the simulator (pcl_terrain_simulate --dem file.tif).
find_package(GDAL QUIET)
if(GDAL_FOUND)
  message(STATUS "GDAL ${GDAL_VERSION} found: GeoTIFF DEMs are read")
else()
  message(STATUS "GDAL not found: GeoTIFF DEMs are refused (install libgdal-dev)")
endif()
