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
  src/cloud_outputs.cpp
  src/progress_bar.cpp
  src/picture_plugin.cpp)
target_include_directories(pcl_terrain_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# Not in unity batches: a tool links only the objects of this static library it calls, and with
# one object per batch pcl_terrain_stepfield pulled the ground options and the ground module's
# PCL libraries (46,000 start-up relocations) into a run that uses neither.
target_compile_options(pcl_terrain_cli PRIVATE ${PCL_TERRAIN_COMPILE_OPTIONS})
target_link_libraries(pcl_terrain_cli PUBLIC pcl_terrain::ground CLI11::CLI11 nlohmann_json::nlohmann_json Threads::Threads
                      PRIVATE ${CMAKE_DL_LIBS})
# Picture plugins are installed in <libdir>/pcl_terrain; the tools find them from their own folder.
file(RELATIVE_PATH _plugin_dir_from_bin /prefix/${CMAKE_INSTALL_BINDIR} /prefix/${CMAKE_INSTALL_LIBDIR}/pcl_terrain)
target_compile_definitions(pcl_terrain_cli PRIVATE PCL_TERRAIN_PLUGIN_DIR_FROM_BIN="${_plugin_dir_from_bin}")

# The options of an optional module's tools, in a library of their own so that the tools and the
# Python module link it only when that module is built: pcl_terrain_cli_<module>.
function(_pcl_terrain_cli_module module source)
  if(NOT TARGET pcl_terrain_${module})
    return()
  endif()
  set(_lib pcl_terrain_cli_${module})
  add_library(${_lib} STATIC ${source})
  target_include_directories(${_lib} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_compile_options(${_lib} PRIVATE ${PCL_TERRAIN_COMPILE_OPTIONS})
  target_link_libraries(${_lib} PUBLIC pcl_terrain_cli pcl_terrain::${module} CLI11::CLI11)
endfunction()
# Block extraction (pcl_terrain_stepfield, pcl_terrain_map); the texton pipeline (pcl_terrain_texton).
_pcl_terrain_cli_module(stepfield src/stepfield_options.cpp)
_pcl_terrain_cli_module(texton src/texton_options.cpp)
