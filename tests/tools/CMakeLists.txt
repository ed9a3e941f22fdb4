# The command-line tools, run as a user runs them, in one executable: one runner (tool_runner.h),
# one file per tool, and the conventions every tool shares (test_tool_conventions.cpp). Inputs come
# from the simulator; a tool that is not built is left out.
set(_tool_targets pcl_terrain_classify pcl_terrain_map pcl_terrain_stepfield_tool pcl_terrain_render
                  pcl_terrain_simulate pcl_terrain_eval pcl_terrain_texton_tool pcl_terrain_ground_tool)
set(_tool_macros PCL_TERRAIN_CLASSIFY_TOOL PCL_TERRAIN_MAP_TOOL PCL_TERRAIN_STEPFIELD_TOOL PCL_TERRAIN_RENDER_TOOL
                 PCL_TERRAIN_SIMULATE_TOOL PCL_TERRAIN_EVAL_TOOL PCL_TERRAIN_TEXTON_TOOL PCL_TERRAIN_GROUND_TOOL)
set(_built_tools "")
set(_definitions "")
foreach(target macro IN ZIP_LISTS _tool_targets _tool_macros)
  if(TARGET ${target})
    list(APPEND _built_tools ${target})
    list(APPEND _definitions ${macro}="$<TARGET_FILE:${target}>")
  endif()
endforeach()
if(NOT _built_tools OR NOT TARGET pcl_terrain_sim)
  return()
endif()

set(_sources tool_runner.cpp tool_inputs.cpp test_tool_conventions.cpp test_hostile_inputs.cpp hostile_corpus.cpp
             test_input_races.cpp test_kill_during_write.cpp test_tool_startup.cpp test_tool_allocator.cpp)
set(_depends pcl_terrain::sim pcl_terrain_cli nlohmann_json::nlohmann_json)
# A tool's own tests, and the libraries they call, join the executable when the tool is built.
macro(_pt_tests_of_tool tool)
  cmake_parse_arguments(_pt "" "" "SOURCES;DEPENDS" ${ARGN})
  if(TARGET ${tool})
    list(APPEND _sources ${_pt_SOURCES})
    list(APPEND _depends ${_pt_DEPENDS})
  endif()
endmacro()
_pt_tests_of_tool(pcl_terrain_classify SOURCES test_classify_tool.cpp test_classify_inlier_band.cpp)
_pt_tests_of_tool(pcl_terrain_map SOURCES test_map_tool.cpp DEPENDS pcl_terrain::stepfield)
_pt_tests_of_tool(pcl_terrain_stepfield_tool SOURCES test_stepfield_tool.cpp DEPENDS pcl_terrain::stepfield)
_pt_tests_of_tool(pcl_terrain_render SOURCES test_render_tool.cpp)
_pt_tests_of_tool(pcl_terrain_ground_tool SOURCES test_ground_tool.cpp test_ground_survey_tool.cpp)
# writeRgbPng, for the corpus's photos and the texton tool's inputs
_pt_tests_of_tool(pcl_terrain_texton_tool DEPENDS pcl_terrain::texton)
if(TARGET pcl_terrain_simulate AND TARGET pcl_terrain_eval)
  list(APPEND _sources test_simulate_eval_tools.cpp test_simulate_dem_tool.cpp)
endif()
pcl_terrain_add_test(test_tools SOURCES ${_sources} DEPENDS ${_depends} ${PCL_IO_LIBRARIES} LABELS tools)
target_compile_definitions(test_tools PRIVATE ${_definitions})
add_dependencies(test_tools ${_built_tools})
# pcl_terrain_ground --dtm's GeoTIFF is read back through GDAL itself, loaded as the library
# loads it. Neither GDAL nor VTK is linked: every test case starts this executable anew, and
# their ~160 libraries cost 0.14 s a start (issue 28).
if(GDAL_FOUND AND TARGET pcl_terrain_ground_tool)
  target_include_directories(test_tools SYSTEM PRIVATE ${GDAL_INCLUDE_DIR})
  target_compile_definitions(test_tools PRIVATE PCL_TERRAIN_HAVE_GDAL)
endif()
if(TARGET pcl_terrain_viz)
  target_compile_definitions(test_tools PRIVATE PCL_TERRAIN_GROUND_PNG)
endif()
if(TARGET pcl_terrain_stepfield_tool AND TARGET pcl_terrain_viz)
  target_compile_definitions(test_tools PRIVATE PCL_TERRAIN_STEPFIELD_PNG PCL_TERRAIN_MAP_PNG_TEST)
endif()
