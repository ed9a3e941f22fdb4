# pcl_terrain_map: block map, features and Ripple-Down Rules over a sequence of frames (issue #6),
# through pcl_terrain::DrivingSession; --map writes the map (its picture needs the viz module).
pcl_terrain_add_app(pcl_terrain_map
  SOURCES main.cpp frame_report.cpp operator_files.cpp map_output.cpp
  DEPENDS pcl_terrain_cli pcl_terrain_options_stepfield pcl_terrain::driving pcl_terrain::stepfield
          CLI11::CLI11 nlohmann_json::nlohmann_json
  VIZ_DEFINITION PCL_TERRAIN_MAP_PNG
  VIZ_SOURCES map_png.cpp)
