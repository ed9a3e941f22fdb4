# The target cannot be called pcl_terrain_stepfield: that is the stepfield module's library
# target (pcl_terrain_add_module names it pcl_terrain_<module>). The installed binary keeps the name.
# --png needs the viz module (this tool is built only with the stepfield module, whose views viz
# then has); without it the option says so.
pcl_terrain_add_app(pcl_terrain_stepfield_tool
  SOURCES main.cpp stepfield_job.cpp stepfield_pictures.cpp
  DEPENDS pcl_terrain_cli pcl_terrain_options_stepfield pcl_terrain::stepfield CLI11::CLI11
          nlohmann_json::nlohmann_json
  OUTPUT_NAME pcl_terrain_stepfield
  VIZ_DEFINITION PCL_TERRAIN_STEPFIELD_PNG
  VIZ_SOURCES stepfield_png.cpp)
