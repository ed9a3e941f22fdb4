find_package(GTest REQUIRED)
include(GoogleTest)

# Synthetic scenes and helpers shared by the tests and benchmarks.
add_library(pcl_terrain_test_support STATIC support/synthetic_clouds.cpp support/ground_scoring.cpp
                                             support/test_files.cpp support/hand_made_images.cpp)
target_include_directories(pcl_terrain_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
find_package(ZLIB REQUIRED)  # hand_made_images.cpp writes PNGs with valid CRCs
find_package(JPEG REQUIRED)  # and encodes JPEGs (baseline and progressive) with known pixels
target_link_libraries(pcl_terrain_test_support PUBLIC pcl_terrain::common PRIVATE ZLIB::ZLIB JPEG::JPEG)
target_compile_options(pcl_terrain_test_support PRIVATE ${PCL_TERRAIN_COMPILE_OPTIONS})
# sharedDataPath()'s fallback when PCL_TERRAIN_SOURCE_DIR is not set (a benchmark run by hand).
set_source_files_properties(support/test_files.cpp PROPERTIES
  COMPILE_DEFINITIONS PCL_TERRAIN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Regenerates samples/classify/*.pcd (not run by the build).
add_executable(make_classify_samples support/make_classify_samples.cpp)
target_link_libraries(make_classify_samples PRIVATE pcl_terrain_test_support ${PCL_IO_LIBRARIES})

# A module's own test folder (sim, stepfield, driving, viz, texton) is built with that module.
foreach(dir common hough ground sim stepfield driving viz texton tools install docs python fuzz)
  set(_module "")
  if(dir MATCHES "^(sim|stepfield|driving|viz|texton)$")
    set(_module ${dir})
  endif()
  pcl_terrain_add_module_subdirectory(${dir} "${_module}")
endforeach()

if(PCL_TERRAIN_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(benchmarks)
endif()
