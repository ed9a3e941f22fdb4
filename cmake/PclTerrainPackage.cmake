# Installs the CMake package so that downstream projects can write
#   find_package(pcl_terrain REQUIRED COMPONENTS hough)
#   target_link_libraries(app pcl_terrain::hough)
include(CMakePackageConfigHelpers)
get_property(PCL_TERRAIN_ALL_COMPONENTS GLOBAL PROPERTY PCL_TERRAIN_COMPONENTS)
# The VTK components the optional modules asked for (viz's list is the superset of texton's).
set(PCL_TERRAIN_VTK_COMPONENTS "")
foreach(t pcl_terrain_viz pcl_terrain_texton)
  if(TARGET ${t})
    get_target_property(_libs ${t} LINK_LIBRARIES)
    foreach(l ${_libs})
      if(l MATCHES "^VTK::(.*)$")
        list(APPEND PCL_TERRAIN_VTK_COMPONENTS ${CMAKE_MATCH_1})
      endif()
    endforeach()
  endif()
endforeach()
list(REMOVE_DUPLICATES PCL_TERRAIN_VTK_COMPONENTS)
string(REPLACE ";" " " PCL_TERRAIN_VTK_COMPONENTS "${PCL_TERRAIN_VTK_COMPONENTS}")
set(PCL_TERRAIN_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/pcl_terrain)
install(EXPORT pcl_terrain-targets NAMESPACE pcl_terrain:: DESTINATION ${PCL_TERRAIN_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/pcl_terrain-config.cmake.in
  ${PROJECT_BINARY_DIR}/pcl_terrain-config.cmake INSTALL_DESTINATION ${PCL_TERRAIN_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/pcl_terrain-config-version.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/pcl_terrain-config.cmake
  ${PROJECT_BINARY_DIR}/pcl_terrain-config-version.cmake DESTINATION ${PCL_TERRAIN_CMAKE_DIR})

# Debian package: `cpack -G DEB` in the build directory (tests/install/run_deb_test.cmake installs it
# and builds a downstream project against it). One package with the libraries, headers, CMake and
# pkg-config files, tools and the driving data; its dependencies are Debian 12's development packages.
set(CPACK_PACKAGE_NAME "pcl-terrain")
set(CPACK_PACKAGE_VENDOR "pcl_terrain authors")
set(CPACK_PACKAGE_CONTACT "pcl_terrain authors <pcl-terrain@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Terrain classification for the Point Cloud Library")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_DEPENDS
    "libpcl-dev (>= 1.13), libeigen3-dev, libflann-dev, nlohmann-json3-dev, libvtk9-dev, libpng-dev, libjpeg-dev, libboost-dev")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
include(CPack)
