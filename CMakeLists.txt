cmake_minimum_required(VERSION 3.16)
# C is required: VTK's MPI target (pulled in through PCL) fails to generate without it.
project(pcl_terrain VERSION 0.2.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Shared libraries by default, as Debian's PCL packages are; -DBUILD_SHARED_LIBS=OFF builds static ones.
option(BUILD_SHARED_LIBS "Build the pcl_terrain modules as shared libraries" ON)
option(PCL_TERRAIN_BUILD_TESTS "Build the GoogleTest suite" ON)
option(PCL_TERRAIN_BUILD_BENCHMARKS "Build the Google Benchmark programs (not run by ctest)" ON)
option(PCL_TERRAIN_UNITY_BUILD "Compile each library's, tool's and test's files in batches of 8 (a clean build in
  about half the CPU time; turn it off when editing one file at a time)" ON)
option(PCL_TERRAIN_BUILD_APPS "Build the command-line tools" ON)
# Hostile-input builds (docs/RELIABILITY.md): sanitizers over everything, libFuzzer harnesses (clang).
set(PCL_TERRAIN_SANITIZE "" CACHE STRING "Sanitizers for every target, e.g. address,undefined (scripts/sanitize.sh)")
option(PCL_TERRAIN_FUZZ "Build the libFuzzer harnesses in tests/fuzz (needs clang; scripts/fuzz.sh)" OFF)
option(PCL_TERRAIN_BUILD_PYTHON "Build the Python module (needs pybind11-dev, python3-dev, python3-numpy)" ON)
# Optional modules (each with its tests and tools). Developers working on one module can
# configure with e.g. -DPCL_TERRAIN_OPTIONAL_MODULES=sim to leave the others out of their build.
set(PCL_TERRAIN_OPTIONAL_MODULES "sim;stepfield;driving;viz;texton" CACHE STRING "Optional modules to build")

# A launcher given on the command line (a timing wrapper, distcc) wins over ccache.
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

if(PCL_TERRAIN_SANITIZE OR PCL_TERRAIN_FUZZ)
  if(PCL_TERRAIN_FUZZ AND NOT PCL_TERRAIN_SANITIZE)
    set(PCL_TERRAIN_SANITIZE address,undefined)
  endif()
  # Debian's PCL and Eigen are built without sanitizers: with ASan's allocator, Eigen's own aligned
  # free of memory PCL allocated mismatches unless Eigen trusts malloc's alignment.
  add_compile_options(-fsanitize=${PCL_TERRAIN_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=undefined
                      -DEIGEN_MALLOC_ALREADY_ALIGNED=1)
  add_link_options(-fsanitize=${PCL_TERRAIN_SANITIZE})
  if(PCL_TERRAIN_FUZZ)
    add_compile_options(-fsanitize=fuzzer-no-link)
  endif()
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(GNUInstallDirs)
# The installed tools find the installed libraries wherever the prefix is.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
include(PclTerrainHelpers)
include(PclTerrainDependencies)

enable_testing()

add_subdirectory(pcl_terrain)
if(PCL_TERRAIN_BUILD_APPS)
  add_subdirectory(apps)
endif()
# The Python module: Debian's interpreter (/usr/bin/python3, where python3-numpy lives), not a pyenv one.
if(PCL_TERRAIN_BUILD_PYTHON AND BUILD_SHARED_LIBS AND TARGET pcl_terrain_options AND TARGET pcl_terrain_driving
   AND TARGET pcl_terrain_texton)
  if(NOT Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 2.6 CONFIG QUIET)
  if(pybind11_FOUND)
    add_subdirectory(pcl_terrain/python)
  else()
    message(STATUS "pybind11 not found: the Python module is not built")
  endif()
endif()
if(PCL_TERRAIN_BUILD_TESTS)
  add_subdirectory(tests)
endif()

include(PclTerrainPackage)
