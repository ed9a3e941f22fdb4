pcl_terrain_add_app(pcl_terrain_classify
  SOURCES main.cpp classify_job.cpp result_format.cpp
  DEPENDS pcl_terrain_cli pcl_terrain::hough nlohmann_json::nlohmann_json)
