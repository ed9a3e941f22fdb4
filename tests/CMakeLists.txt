find_package(GTest REQUIRED)
include(GoogleTest)

# Synthetic scenes and helpers shared by the tests and benchmarks.
add_library(pcl_terrain_test_support STATIC support/synthetic_clouds.cpp support/ground_scoring.cpp)
target_include_directories(pcl_terrain_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pcl_terrain_test_support PUBLIC pcl_terrain::common)
# Tests that run the tools need them built first.
target_compile_options(pcl_terrain_test_support PRIVATE ${PCL_TERRAIN_COMPILE_OPTIONS})

# Regenerates samples/classify/*.pcd (not run by the build).
add_executable(make_classify_samples support/make_classify_samples.cpp)
target_link_libraries(make_classify_samples PRIVATE pcl_terrain_test_support ${PCL_IO_LIBRARIES})

foreach(dir common hough sim stepfield driving viz texton tools install docs python fuzz)
  set(_optional sim stepfield driving viz texton)
  if(dir IN_LIST _optional AND NOT dir IN_LIST PCL_TERRAIN_OPTIONAL_MODULES)
    continue()
  endif()
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

if(PCL_TERRAIN_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(benchmarks)
endif()
