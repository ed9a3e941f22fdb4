# The target cannot be called pcl_terrain_stepfield: that is the stepfield module's library
# target (pcl_terrain_add_module names it pcl_terrain_<module>). The installed binary keeps the name.
set(_sources main.cpp stepfield_job.cpp)
set(_depends pcl_terrain_cli pcl_terrain_cli_stepfield pcl_terrain::stepfield CLI11::CLI11 nlohmann_json::nlohmann_json)
# --png needs the viz module built with its stepfield views; without it the option says so.
set(_with_png OFF)
if(TARGET pcl_terrain_viz AND TARGET pcl_terrain_stepfield)
  set(_with_png ON)
  list(APPEND _sources stepfield_png.cpp)
  list(APPEND _depends pcl_terrain::viz)
endif()
pcl_terrain_add_app(pcl_terrain_stepfield_tool SOURCES ${_sources} DEPENDS ${_depends})
set_target_properties(pcl_terrain_stepfield_tool PROPERTIES OUTPUT_NAME pcl_terrain_stepfield)
if(_with_png)
  target_compile_definitions(pcl_terrain_stepfield_tool PRIVATE PCL_TERRAIN_STEPFIELD_PNG)
  # Registers VTK's FreeType text renderer, which the pictures' labels need.
  vtk_module_autoinit(TARGETS pcl_terrain_stepfield_tool MODULES ${VTK_LIBRARIES})
endif()
