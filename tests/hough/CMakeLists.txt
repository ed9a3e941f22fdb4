pcl_terrain_add_test(test_hough
  SOURCES
    test_plane_hough_space.cpp
    test_vote_kernels.cpp
    test_hough_plane_classifier.cpp
    test_decision_extensions.cpp
    test_drivable_ground_filter.cpp
    test_hough_plane_segmentation.cpp
    test_pcl_contracts.cpp
    test_plane_refinement.cpp
    test_refinement_identical.cpp
    test_level_kernel.cpp
  DEPENDS pcl_terrain::hough ${PCL_SEGMENTATION_LIBRARIES} ${PCL_SAMPLE_CONSENSUS_LIBRARIES} ${PCL_IO_LIBRARIES}
  LABELS hough)

# End to end on real LiDAR scans from ../shared/data, and the plane refinement against PCL's
# RANSAC on them (skipped when the folder is absent).
pcl_terrain_add_test(test_real_data
  SOURCES test_real_data.cpp test_refinement_real_data.cpp
  DEPENDS pcl_terrain::hough ${PCL_SEGMENTATION_LIBRARIES} ${PCL_SAMPLE_CONSENSUS_LIBRARIES}
  LABELS hough real_data)
