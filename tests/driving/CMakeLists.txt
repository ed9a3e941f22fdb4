pcl_terrain_add_test(test_driving
  SOURCES
    test_rdr_case.cpp
    test_ripple_down_rules.cpp
    test_rdr_acquisition.cpp
    test_rdr_file.cpp
    test_block_feature_detector.cpp
    test_detector_set.cpp
    test_driving_session_attitude.cpp
  DEPENDS pcl_terrain::driving
  LABELS driving)
