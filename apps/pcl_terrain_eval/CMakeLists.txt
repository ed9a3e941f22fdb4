pcl_terrain_add_app(pcl_terrain_eval
  SOURCES main.cpp dem_report.cpp manifest.cpp methods.cpp report.cpp threshold_fit.cpp
  DEPENDS pcl_terrain_cli pcl_terrain::hough pcl_terrain::sim ${PCL_SEGMENTATION_LIBRARIES} ${PCL_SAMPLE_CONSENSUS_LIBRARIES}
          CLI11::CLI11 nlohmann_json::nlohmann_json)
