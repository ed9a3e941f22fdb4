# Range-sensor scene simulator: labelled organised clouds, the ground truth for tests and evaluation.
pcl_terrain_add_module(sim
  SOURCES
    src/primitive.cpp
    src/scene.cpp
    src/scene_label.cpp
    src/scene_library.cpp
    src/scenes_indoor.cpp
    src/scenes_outdoor.cpp
    src/scenes_planetary.cpp
    src/sensor_model.cpp
    src/simulator.cpp
    src/stepfield.cpp
  PUBLIC_DEPENDS pcl_terrain::common
  PKGCONFIG_REQUIRES pcl_terrain_common)
