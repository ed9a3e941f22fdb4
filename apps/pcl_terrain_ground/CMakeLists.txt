# pcl_terrain_ground: whole-scan ground segmentation (issue 12). The grid's PNG needs the viz module;
# without it --grid writes the PCD and CSV only and says so in --help. The target cannot be called
# pcl_terrain_ground: that is the ground library's target name; the binary keeps the documented name.
pcl_terrain_add_app(pcl_terrain_ground_tool
  SOURCES main.cpp ground_job.cpp ground_format.cpp ground_pictures.cpp map_output.cpp
    ground_outputs_las.cpp dtm_writer.cpp
  DEPENDS pcl_terrain_cli pcl_terrain::ground CLI11::CLI11 nlohmann_json::nlohmann_json
  VIZ_DEFINITION PCL_TERRAIN_GROUND_PNG
  VIZ_SOURCES ground_png.cpp map_png.cpp
  OUTPUT_NAME pcl_terrain_ground)
