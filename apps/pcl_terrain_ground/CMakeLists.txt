# pcl_terrain_ground: whole-scan ground segmentation (issue 12). The grid's PNG needs the viz module;
# without it --grid writes the PCD and CSV only and says so in --help.
set(_sources main.cpp ground_job.cpp ground_format.cpp ground_png.cpp)
set(_depends pcl_terrain_cli pcl_terrain::hough CLI11::CLI11 nlohmann_json::nlohmann_json)
if(TARGET pcl_terrain_viz)
  list(APPEND _depends pcl_terrain::viz)
endif()
pcl_terrain_add_app(pcl_terrain_ground SOURCES ${_sources} DEPENDS ${_depends})
if(TARGET pcl_terrain_viz)
  target_compile_definitions(pcl_terrain_ground PRIVATE PCL_TERRAIN_GROUND_PNG)
  # Registers VTK's FreeType text renderer, which the picture's labels need.
  vtk_module_autoinit(TARGETS pcl_terrain_ground MODULES ${VTK_LIBRARIES})
endif()
