# Google Benchmark programs: built with PCL_TERRAIN_BUILD_BENCHMARKS, never run by ctest.
# bench_hough_voting also times PCL's RANSAC plane fit as the baseline, hence the PCL libraries.
set(_bench_hough_deps pcl_terrain::hough ${PCL_LIBRARIES})
# The lead's classifier is benchmarked only once its instantiation exists (see the source).
if(EXISTS ${PROJECT_SOURCE_DIR}/pcl_terrain/hough/src/hough_plane_classifier.cpp)
  set(_bench_hough_classifier 1)
else()
  set(_bench_hough_classifier 0)
endif()
pcl_terrain_add_benchmark(bench_hough_voting
  SOURCES bench_hough_voting.cpp
  DEPENDS ${_bench_hough_deps})
target_include_directories(bench_hough_voting PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(bench_hough_voting PRIVATE
  PCL_TERRAIN_BENCH_CLASSIFIER=${_bench_hough_classifier})
