# Pieces every command-line tool shares: the tool shell (options, --version, JSON Lines, failures,
# exit codes), the sensor mount and classifier options, ordered parallel batches, the progress bar.
# Not installed: tools link it statically.
add_library(pcl_terrain_cli STATIC
  src/tool_shell.cpp
  src/mount_options.cpp
  src/terrain_options.cpp
  src/ground_options.cpp
  src/keyword_options.cpp
  src/classifier_options.cpp
  src/batch_runner.cpp
  src/progress_bar.cpp)
target_include_directories(pcl_terrain_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_options(pcl_terrain_cli PRIVATE ${PCL_TERRAIN_COMPILE_OPTIONS})
target_link_libraries(pcl_terrain_cli PUBLIC pcl_terrain::hough CLI11::CLI11 nlohmann_json::nlohmann_json Threads::Threads)

# The block-extraction options of the stepfield tools (pcl_terrain_stepfield, pcl_terrain_map).
if(TARGET pcl_terrain_stepfield)
  add_library(pcl_terrain_cli_stepfield STATIC src/stepfield_options.cpp)
  target_include_directories(pcl_terrain_cli_stepfield PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_compile_options(pcl_terrain_cli_stepfield PRIVATE ${PCL_TERRAIN_COMPILE_OPTIONS})
  target_link_libraries(pcl_terrain_cli_stepfield PUBLIC pcl_terrain_cli pcl_terrain::stepfield CLI11::CLI11)
endif()
