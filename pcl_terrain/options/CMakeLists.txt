# The option layer: every option of the tools' pipelines (names, defaults, help, checks) registered
# once on a CLI11 app, and the same options from (name, value) pairs for the Python module. The
# tools (apps/) and the bindings (python/) both stand on it, so neither includes the other.
# Static and not installed: its headers name CLI11 and are the tools' surface, not the library's
# API (a library user sets the settings structs of each module directly).
# Not in unity batches: a tool links only the objects of these static libraries it calls, and with
# one object per batch pcl_terrain_stepfield pulled the ground options and the ground module's
# PCL libraries (46,000 start-up relocations) into a run that uses neither.
add_library(pcl_terrain_options STATIC
  src/keyword_options.cpp
  src/mount_options.cpp
  src/classifier_options.cpp
  src/terrain_options.cpp
  src/ground_options.cpp)
target_include_directories(pcl_terrain_options PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_options(pcl_terrain_options PRIVATE ${PCL_TERRAIN_COMPILE_OPTIONS})
target_link_libraries(pcl_terrain_options PUBLIC pcl_terrain::ground CLI11::CLI11 nlohmann_json::nlohmann_json)

# The options of an optional module, in a library of their own so that the tools and the Python
# module link it only when that module is built: pcl_terrain_options_<module>.
function(_pcl_terrain_options_module module source)
  if(NOT TARGET pcl_terrain_${module})
    return()
  endif()
  set(_lib pcl_terrain_options_${module})
  add_library(${_lib} STATIC ${source})
  target_include_directories(${_lib} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_compile_options(${_lib} PRIVATE ${PCL_TERRAIN_COMPILE_OPTIONS})
  target_link_libraries(${_lib} PUBLIC pcl_terrain_options pcl_terrain::${module})
endfunction()
# Block extraction (pcl_terrain_stepfield, pcl_terrain_map, Python's extract_blocks); the texton
# pipeline (pcl_terrain_texton, Python's TextonClassifier).
_pcl_terrain_options_module(stepfield src/stepfield_options.cpp)
_pcl_terrain_options_module(texton src/texton_options.cpp)
