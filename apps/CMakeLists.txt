# Every tool lives in apps/<tool>/ with its own CMakeLists.txt (pcl_terrain_add_app).
file(GLOB _pcl_terrain_tool_dirs LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT _pcl_terrain_tool_dirs)
foreach(dir ${_pcl_terrain_tool_dirs})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
