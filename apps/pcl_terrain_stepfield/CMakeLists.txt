# The target cannot be called pcl_terrain_stepfield: that is the stepfield module's library
# target (pcl_terrain_add_module names it pcl_terrain_<module>). The installed binary keeps the name.
pcl_terrain_add_app(pcl_terrain_stepfield_tool
  SOURCES main.cpp stepfield_job.cpp
  DEPENDS pcl_terrain::stepfield CLI11::CLI11 nlohmann_json::nlohmann_json)
set_target_properties(pcl_terrain_stepfield_tool PROPERTIES OUTPUT_NAME pcl_terrain_stepfield)
