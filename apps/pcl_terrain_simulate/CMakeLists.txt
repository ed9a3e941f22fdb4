pcl_terrain_add_app(pcl_terrain_simulate
  SOURCES main.cpp snapshot_writer.cpp dataset_spec.cpp dataset_runner.cpp dataset_writer.cpp dem_runner.cpp
  DEPENDS pcl_terrain_cli pcl_terrain::sim CLI11::CLI11 nlohmann_json::nlohmann_json)
