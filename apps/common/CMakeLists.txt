# Pieces every command-line tool shares: the classifier's options, ordered parallel batches,
# the progress bar. Not installed: tools link it statically.
add_library(pcl_terrain_cli STATIC
  src/classifier_options.cpp
  src/batch_runner.cpp
  src/progress_bar.cpp)
target_include_directories(pcl_terrain_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_options(pcl_terrain_cli PRIVATE ${PCL_TERRAIN_COMPILE_OPTIONS})
target_link_libraries(pcl_terrain_cli PUBLIC pcl_terrain::hough CLI11::CLI11 Threads::Threads)
