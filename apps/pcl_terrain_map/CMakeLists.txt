# pcl_terrain_map: block map, features and Ripple-Down Rules over a sequence of frames (issue #6),
# through pcl_terrain::DrivingSession; --map writes the map (its picture needs the viz module).
set(_sources main.cpp frame_report.cpp operator_files.cpp map_output.cpp)
set(_depends pcl_terrain_cli pcl_terrain_cli_stepfield pcl_terrain::driving pcl_terrain::stepfield CLI11::CLI11
             nlohmann_json::nlohmann_json)
if(TARGET pcl_terrain_viz)
  list(APPEND _depends pcl_terrain::viz)
endif()
pcl_terrain_add_app(pcl_terrain_map SOURCES ${_sources} DEPENDS ${_depends})
if(TARGET pcl_terrain_viz)
  target_compile_definitions(pcl_terrain_map PRIVATE PCL_TERRAIN_MAP_PNG)
  vtk_module_autoinit(TARGETS pcl_terrain_map MODULES ${VTK_LIBRARIES})
endif()
