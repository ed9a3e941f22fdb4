# Every tool lives in apps/<tool>/ with its own CMakeLists.txt (pcl_terrain_add_app).
file(GLOB _pcl_terrain_tool_dirs LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT _pcl_terrain_tool_dirs)
# Tools that belong to an optional module are built only with that module.
set(_tool_module_pcl_terrain_simulate sim)
set(_tool_module_pcl_terrain_eval sim)
set(_tool_module_pcl_terrain_render viz)
set(_tool_module_pcl_terrain_stepfield stepfield)
set(_tool_module_pcl_terrain_map driving)
set(_tool_module_pcl_terrain_texton texton)
foreach(dir ${_pcl_terrain_tool_dirs})
  pcl_terrain_add_module_subdirectory(${dir} "${_tool_module_${dir}}")
endforeach()
