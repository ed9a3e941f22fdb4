# One folder per module; order follows the dependency graph.
add_subdirectory(common)
add_subdirectory(hough)
add_subdirectory(ground)
# In dependency order whatever order the user listed them in (viz draws stepfield views; driving uses stepfield blocks).
foreach(module sim stepfield driving viz texton)
  pcl_terrain_add_module_subdirectory(${module} ${module})
endforeach()

# The option layer stands on the modules above and under the tools and the Python module, which
# both parse options through it (docs/ARCHITECTURE.md). The Python module is added from the top
# level (see CMakeLists.txt).
if(PCL_TERRAIN_BUILD_APPS OR PCL_TERRAIN_BUILD_PYTHON)
  add_subdirectory(options)
endif()
