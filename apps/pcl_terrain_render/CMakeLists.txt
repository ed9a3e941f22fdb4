pcl_terrain_add_app(pcl_terrain_render
  SOURCES main.cpp render_cli.cpp render_job.cpp
  DEPENDS pcl_terrain::viz pcl_terrain::hough pcl_terrain::common pcl_terrain_cli nlohmann_json::nlohmann_json)
