pcl_terrain_add_test(test_sim
  SOURCES test_sensor_geometry.cpp test_labels.cpp test_scene_label.cpp test_scenes.cpp
  DEPENDS pcl_terrain::sim
  LABELS sim)

# The tools' behaviour on good and bad input (only when the apps are built).
if(TARGET pcl_terrain_simulate AND TARGET pcl_terrain_eval)
  pcl_terrain_add_test(test_sim_cli
    SOURCES test_sim_cli.cpp
    DEPENDS nlohmann_json::nlohmann_json
    LABELS sim)
  target_compile_definitions(test_sim_cli PRIVATE
    SIMULATE_EXE="$<TARGET_FILE:pcl_terrain_simulate>" EVAL_EXE="$<TARGET_FILE:pcl_terrain_eval>")
  add_dependencies(test_sim_cli pcl_terrain_simulate pcl_terrain_eval)
endif()
