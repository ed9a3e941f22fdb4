# The command-line tools, run as a user runs them (only when the tools are built).
if(TARGET pcl_terrain_classify)
pcl_terrain_add_test(test_classify_tool
  SOURCES test_classify_tool.cpp tool_runner.cpp
  DEPENDS pcl_terrain::common nlohmann_json::nlohmann_json
  LABELS apps)
target_compile_definitions(test_classify_tool PRIVATE
  PCL_TERRAIN_CLASSIFY_TOOL="$<TARGET_FILE:pcl_terrain_classify>")
add_dependencies(test_classify_tool pcl_terrain_classify)
# --inlier-distance reaches the labels (issue 12).
pcl_terrain_add_test(test_classify_inlier_band
  SOURCES test_classify_inlier_band.cpp tool_runner.cpp
  DEPENDS pcl_terrain::common nlohmann_json::nlohmann_json
  LABELS apps)
target_compile_definitions(test_classify_inlier_band PRIVATE
  PCL_TERRAIN_CLASSIFY_TOOL="$<TARGET_FILE:pcl_terrain_classify>")
add_dependencies(test_classify_inlier_band pcl_terrain_classify)
endif()

if(TARGET pcl_terrain_map)
pcl_terrain_add_test(test_map_tool
  SOURCES test_map_tool.cpp tool_runner.cpp
  DEPENDS pcl_terrain::common nlohmann_json::nlohmann_json
  LABELS apps)
target_compile_definitions(test_map_tool PRIVATE PCL_TERRAIN_MAP_TOOL="$<TARGET_FILE:pcl_terrain_map>")
add_dependencies(test_map_tool pcl_terrain_map)
endif()

# End-to-end on real LiDAR scans from ../shared/data (skipped when the folder is absent).
pcl_terrain_add_test(test_real_data
  SOURCES test_real_data.cpp
  DEPENDS pcl_terrain::hough
  LABELS apps real_data)

# HoughGroundSegmentation on the real scans of ../shared/data (skipped when the folder is absent).
pcl_terrain_add_test(test_ground_real_data
  SOURCES test_ground_real_data.cpp test_refinement_real_data.cpp
  DEPENDS pcl_terrain::hough ${PCL_SEGMENTATION_LIBRARIES} ${PCL_SAMPLE_CONSENSUS_LIBRARIES}
  LABELS apps real_data)

if(TARGET pcl_terrain_ground)
pcl_terrain_add_test(test_ground_tool
  SOURCES test_ground_tool.cpp tool_runner.cpp
  DEPENDS pcl_terrain::common nlohmann_json::nlohmann_json
  LABELS apps)
target_compile_definitions(test_ground_tool PRIVATE PCL_TERRAIN_GROUND_TOOL="$<TARGET_FILE:pcl_terrain_ground>")
add_dependencies(test_ground_tool pcl_terrain_ground)
endif()
