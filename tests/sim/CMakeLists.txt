pcl_terrain_add_test(test_sim
  SOURCES test_sensor_geometry.cpp test_labels.cpp test_scene_label.cpp test_scenes.cpp
  DEPENDS pcl_terrain::sim
  LABELS sim)
