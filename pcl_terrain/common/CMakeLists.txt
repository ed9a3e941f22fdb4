# No pcl_io: Debian's links VTK, OpenNI and libpcap (150 libraries loaded by every tool, issue 28);
# the PCD, PLY and LAS readers and writers are our own.
pcl_terrain_add_module(common
  SOURCES
    src/cloud_io.cpp
    src/coordinate_range.cpp
    src/pcd_header_check.cpp
    src/pcd_body_reader.cpp
    src/lzf_decompress.cpp
    src/npy_reader.cpp
    src/float_records_reader.cpp
    src/ply_header.cpp
    src/ply_reader.cpp
    src/las_point.cpp
    src/las_header_check.cpp
    src/las_reader.cpp
    src/las_writer.cpp
    src/atomic_write.cpp
    src/pcd_writer.cpp
    src/lzf_compress.cpp
    src/io_util.cpp
    src/input_files.cpp
    src/number_text.cpp
    src/sensor_mount.cpp
    src/robot_region.cpp
    src/range_image_preprocessor.cpp
    src/json_lines.cpp
    src/json_input.cpp
    src/text_file.cpp
    src/geotiff_writer.cpp
    src/pose_file.cpp
  PUBLIC_DEPENDS ${PCL_COMMON_LIBRARIES} ${PCL_FILTERS_LIBRARIES} Eigen3::Eigen nlohmann_json::nlohmann_json
  PKGCONFIG_REQUIRES pcl_common pcl_filters eigen3 nlohmann_json)
target_include_directories(pcl_terrain_common SYSTEM PUBLIC ${PCL_INCLUDE_DIRS})
# GeoTIFF writing only when GDAL is there (Debian's libgdal-dev); without it writeGeoTiff() says so.
# GDAL's headers only: the library is loaded on first use (gdal_api.cpp).
if(GDAL_FOUND)
  target_sources(pcl_terrain_common PRIVATE src/gdal_api.cpp)
  target_include_directories(pcl_terrain_common SYSTEM PRIVATE ${GDAL_INCLUDE_DIR})
  target_compile_definitions(pcl_terrain_common PRIVATE PCL_TERRAIN_HAVE_GDAL
                             PCL_TERRAIN_GDAL_SONAME="${PCL_TERRAIN_GDAL_SONAME}")
  target_link_libraries(pcl_terrain_common PRIVATE ${CMAKE_DL_LIBS})
endif()
# The version header from project(VERSION): tools print it with --version.
configure_file(include/pcl_terrain/common/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/include/pcl_terrain/common/version.h @ONLY)
target_include_directories(pcl_terrain_common PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/include/pcl_terrain/common/version.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/pcl_terrain/common
  COMPONENT dev)
# File-local names that clash with another file's in a unity batch (pcl_terrain_batch_sources).
set_source_files_properties(src/input_files.cpp src/pose_file.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
