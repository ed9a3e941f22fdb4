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
install(EXPORT pcl_terrain-targets NAMESPACE pcl_terrain:: DESTINATION ${PCL_TERRAIN_CMAKE_DIR}
  COMPONENT dev)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/pcl_terrain-config.cmake.in
  ${PROJECT_BINARY_DIR}/pcl_terrain-config.cmake INSTALL_DESTINATION ${PCL_TERRAIN_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/pcl_terrain-config-version.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/pcl_terrain-config.cmake
  ${PROJECT_BINARY_DIR}/pcl_terrain-config-version.cmake DESTINATION ${PCL_TERRAIN_CMAKE_DIR}
  COMPONENT dev)

# Debian packages: `cpack -G DEB` in the build directory (tests/install/run_deb_test.cmake builds
# them, runs lintian, installs them and builds a downstream project against them). Split as Debian
# splits a library (https://www.debian.org/doc/debian-policy/ch-sharedlibs.html):
#   libpcl-terrain<MAJOR.MINOR>  the shared libraries (named by their SONAME) and the driving data
#   libpcl-terrain-dev           headers, .so links, CMake and pkg-config files
#   pcl-terrain-tools            the command-line tools
#   python3-pcl-terrain          the Python module (needs python3-numpy at run time)
# Run-time dependencies come from dpkg-shlibdeps; the libraries get a shlibs file; binaries are
# stripped; each package carries the licence as its copyright file.
set(_abi ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
set(_pkg_libs libpcl-terrain${_abi})
set(_pkg_dev libpcl-terrain-dev)
set(_pkg_tools pcl-terrain-tools)
set(_pkg_python python3-pcl-terrain)
set(CPACK_PACKAGE_NAME "pcl-terrain")
set(CPACK_PACKAGE_VENDOR "pcl_terrain authors")
# The maintainer field: lintian refuses a host without a domain; set yours when you build packages.
set(PCL_TERRAIN_PACKAGE_CONTACT "pcl_terrain authors <pcl-terrain@example.org>" CACHE STRING
    "Maintainer of the Debian packages (name <email>)")
set(CPACK_PACKAGE_CONTACT "${PCL_TERRAIN_PACKAGE_CONTACT}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Terrain classification for the Point Cloud Library")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_DEBIAN_ENABLE_COMPONENT_DEPENDS ON)  # dev, tools and python depend on the libraries' package
set(CPACK_COMPONENTS_ALL libs dev tools)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# dpkg-shlibdeps runs in each package's staging folder (<staging>/<component>) and must find
# our own libraries in the libs package's: a relative -l path reaches it from every component.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS_PRIVATE_DIRS ../libs/usr/${CMAKE_INSTALL_LIBDIR})
set(CPACK_DEBIAN_LIBS_PACKAGE_NAME ${_pkg_libs})
set(CPACK_DEBIAN_LIBS_PACKAGE_SECTION libs)
# GDAL is loaded when a GeoTIFF is asked for, not linked, so dpkg-shlibdeps cannot see it: the
# package of the library it was built against (libgdal.so.32 -> libgdal32) is recommended.
if(PCL_TERRAIN_GDAL_SONAME MATCHES "^lib([a-z]+)\\.so\\.([0-9]+)$")
  set(CPACK_DEBIAN_LIBS_PACKAGE_RECOMMENDS "lib${CMAKE_MATCH_1}${CMAKE_MATCH_2}")
endif()
set(CPACK_DEBIAN_PACKAGE_GENERATE_SHLIBS ON)
set(CPACK_DEBIAN_PACKAGE_GENERATE_SHLIBS_POLICY ">=")
# Shared libraries in /usr/lib: the ldconfig trigger Debian policy asks for (8.1.1).
file(WRITE ${PROJECT_BINARY_DIR}/debian/libs/triggers "activate-noawait ldconfig\n")
set(CPACK_DEBIAN_LIBS_PACKAGE_CONTROL_EXTRA ${PROJECT_BINARY_DIR}/debian/libs/triggers)
set(CPACK_COMPONENT_LIBS_DESCRIPTION "Terrain classification for the Point Cloud Library - libraries
 Hough-transform drivable-ground classifier, whole-scan ground segmentation, stepfield block
 terrain model and driving rules, texton ground-material classifier, off-screen renderings.")
set(CPACK_DEBIAN_DEV_PACKAGE_NAME ${_pkg_dev})
set(CPACK_DEBIAN_DEV_PACKAGE_SECTION libdevel)
set(CPACK_COMPONENT_DEV_DEPENDS libs)
set(CPACK_DEBIAN_DEV_PACKAGE_DEPENDS
    "libpcl-dev (>= 1.13), libeigen3-dev, libflann-dev, nlohmann-json3-dev, libvtk9-dev, libpng-dev, libjpeg-dev, libboost-dev")
set(CPACK_COMPONENT_DEV_DESCRIPTION "Terrain classification for the Point Cloud Library - development files
 Headers, CMake package (find_package(pcl_terrain COMPONENTS ...)) and pkg-config files.")
set(CPACK_DEBIAN_TOOLS_PACKAGE_NAME ${_pkg_tools})
set(CPACK_COMPONENT_TOOLS_DEPENDS libs)
set(CPACK_COMPONENT_TOOLS_DESCRIPTION "Terrain classification for the Point Cloud Library - tools
 pcl_terrain_classify, _ground, _stepfield, _map, _texton, _render, _simulate and _eval: folders
 of point clouds and photos in, JSON Lines, labelled clouds and pictures out.")
if(TARGET _pcl_terrain)
  list(APPEND CPACK_COMPONENTS_ALL python)
  set(CPACK_DEBIAN_PYTHON_PACKAGE_NAME ${_pkg_python})
  set(CPACK_DEBIAN_PYTHON_PACKAGE_SECTION python)
  set(CPACK_COMPONENT_PYTHON_DEPENDS libs)
  # The module is built for Debian 12's Python 3.11; numpy is imported by the module itself.
  set(CPACK_DEBIAN_PYTHON_PACKAGE_DEPENDS "python3 (>= 3.11), python3 (<< 3.12), python3-numpy")
  set(CPACK_COMPONENT_PYTHON_DESCRIPTION "Terrain classification for the Point Cloud Library - Python 3
 The classifiers, ground segmentation, stepfield blocks and readers on NumPy arrays.")
endif()
# Each package's copyright (the licence) and changelog (CHANGELOG.md, gzip -9 as policy 12.7 asks).
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/debian/doc)
configure_file(${PROJECT_SOURCE_DIR}/CHANGELOG.md ${PROJECT_BINARY_DIR}/debian/doc/changelog COPYONLY)
file(ARCHIVE_CREATE OUTPUT ${PROJECT_BINARY_DIR}/debian/doc/changelog.gz
  PATHS ${PROJECT_BINARY_DIR}/debian/doc/changelog FORMAT raw COMPRESSION GZip COMPRESSION_LEVEL 9)
foreach(_component libs dev tools python)
  install(FILES ${PROJECT_SOURCE_DIR}/LICENSE DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/${_pkg_${_component}}
    RENAME copyright COMPONENT ${_component})
  install(FILES ${PROJECT_BINARY_DIR}/debian/doc/changelog.gz
    DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/${_pkg_${_component}} COMPONENT ${_component})
endforeach()
include(CPack)
