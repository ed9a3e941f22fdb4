# pcl_terrain_eval. PCL's RANSAC plane (the baseline) is its plugin libpcl_terrain_eval_baselines.so
# (ransac_baseline.cpp), loaded by the runs that use it: linked, PCL's segmentation library and the
# algorithm libraries under it cost 60 ms before main on every run (issue 28).
pcl_terrain_add_app(pcl_terrain_eval
  SOURCES main.cpp dem_report.cpp manifest.cpp methods.cpp report.cpp threshold_fit.cpp
    ransac_baseline_loader.cpp
  DEPENDS pcl_terrain_cli pcl_terrain::hough pcl_terrain::sim CLI11::CLI11 nlohmann_json::nlohmann_json)
pcl_terrain_add_tool_plugin(pcl_terrain_eval pcl_terrain_eval baselines
  SOURCES ransac_baseline.cpp
  DEPENDS ${PCL_SEGMENTATION_LIBRARIES} ${PCL_SAMPLE_CONSENSUS_LIBRARIES})
