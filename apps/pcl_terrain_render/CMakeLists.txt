# pcl_terrain_render: every run draws, but the drawing (render_job.cpp, VTK) is its picture plugin,
# loaded for the first input: --help, --version and usage errors load no VTK (issue 28).
pcl_terrain_add_app(pcl_terrain_render
  SOURCES main.cpp render_cli.cpp render_pictures.cpp
  DEPENDS pcl_terrain::hough pcl_terrain::common pcl_terrain_cli nlohmann_json::nlohmann_json
  VIZ_DEFINITION PCL_TERRAIN_RENDER_PICTURES
  VIZ_SOURCES render_job.cpp)
