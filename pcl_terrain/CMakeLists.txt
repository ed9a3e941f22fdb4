# One folder per module; order follows the dependency graph.
add_subdirectory(common)
add_subdirectory(hough)
add_subdirectory(ground)
# In dependency order whatever order the user listed them in (viz draws stepfield views; driving uses stepfield blocks).
foreach(module sim stepfield driving viz texton)
  pcl_terrain_add_module_subdirectory(${module} ${module})
endforeach()

# The Python module needs the tools' shared option parsers (apps/common) and the stepfield/driving
# modules; it is added from the top level after apps/ (see CMakeLists.txt).
