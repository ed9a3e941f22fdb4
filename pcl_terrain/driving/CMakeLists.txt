# Driving decisions (seed 003, III C): block feature detectors over the terrain model's blocks and
# Ripple-Down Rules that map the detected features (and attitude) to a driving action.
pcl_terrain_add_module(driving
  SOURCES
    src/rdr_case.cpp
    src/ripple_down_rules.cpp
    src/rdr_json.cpp
    src/rdr_text.cpp
    src/json_file.cpp
    src/block_region.cpp
    src/block_feature_detector.cpp
    src/detector_set.cpp
    src/detector_set_json.cpp
    src/driving_data.cpp
    src/condition_text.cpp
    src/driving_session.cpp
    src/map_record.cpp
  PUBLIC_DEPENDS pcl_terrain::stepfield nlohmann_json::nlohmann_json
  PKGCONFIG_REQUIRES pcl_terrain_stepfield nlohmann_json)
# The default detectors and the seed's example rules: the map tool reads them from here when
# installed (share/pcl_terrain/driving) and tests read them from the source tree.
install(FILES data/detectors.json data/rules_seed_example.json
  DESTINATION ${CMAKE_INSTALL_DATADIR}/pcl_terrain/driving COMPONENT libs)
target_compile_definitions(pcl_terrain_driving PRIVATE
  PCL_TERRAIN_DRIVING_INSTALLED_DATA="${CMAKE_INSTALL_FULL_DATADIR}/pcl_terrain/driving"
  PCL_TERRAIN_DRIVING_SOURCE_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
# File-local names that clash with another file's in a unity batch (pcl_terrain_batch_sources).
set_source_files_properties(src/rdr_json.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
