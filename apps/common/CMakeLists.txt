# Pieces every command-line tool shares: the tool shell (--version, --json, -q, failures, exit
# codes), ordered parallel batches, output files, the progress bar, tool plugins. The options
# themselves are the option layer's (pcl_terrain/options), shared with the Python module.
# Not installed: tools link it statically.
add_library(pcl_terrain_cli STATIC
  src/tool_shell.cpp
  src/batch_runner.cpp
  src/cloud_outputs.cpp
  src/progress_bar.cpp
  src/tool_plugin.cpp
  src/tool_allocator.cpp)
target_include_directories(pcl_terrain_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# Not in unity batches: a tool links only the objects of this static library it calls, and with
# one object per batch pcl_terrain_stepfield pulled the ground code and the ground module's
# PCL libraries (46,000 start-up relocations) into a run that uses neither.
target_compile_options(pcl_terrain_cli PRIVATE ${PCL_TERRAIN_COMPILE_OPTIONS})
target_link_libraries(pcl_terrain_cli PUBLIC pcl_terrain_options pcl_terrain::ground CLI11::CLI11 nlohmann_json::nlohmann_json Threads::Threads
                      PRIVATE ${CMAKE_DL_LIBS})
# Picture plugins are installed in <libdir>/pcl_terrain; the tools find them from their own folder.
file(RELATIVE_PATH _plugin_dir_from_bin /prefix/${CMAKE_INSTALL_BINDIR} /prefix/${CMAKE_INSTALL_LIBDIR}/pcl_terrain)
target_compile_definitions(pcl_terrain_cli PRIVATE PCL_TERRAIN_PLUGIN_DIR_FROM_BIN="${_plugin_dir_from_bin}")
