# One folder per module; order follows the dependency graph.
add_subdirectory(common)
add_subdirectory(hough)
foreach(module ${PCL_TERRAIN_OPTIONAL_MODULES})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
