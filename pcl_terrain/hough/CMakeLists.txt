pcl_terrain_add_module(hough
  SOURCES
    src/hough_space_settings.cpp
    src/decision_thresholds.cpp
    src/terrain_classification.cpp
    src/hough_decision.cpp
    src/hough_plane_classifier.cpp
    src/drivable_ground_filter.cpp
    src/hough_plane_segmentation.cpp
    src/hough_terrain_pipeline.cpp
    src/dominant_plane.cpp
    src/hough_sample_consensus.cpp
    src/terrain_feature_estimation.cpp
    src/classification_record.cpp
    src/plane_hough_space.cpp
    src/level_kernel.cpp
    src/refine_avx2.cpp
    src/vote_dispatch.cpp
    src/vote_reference.cpp
    src/vote_portable.cpp
    src/vote_avx2.cpp
    src/vote_avx512.cpp
  PUBLIC_DEPENDS pcl_terrain::common ${PCL_FILTERS_LIBRARIES} ${PCL_SAMPLE_CONSENSUS_LIBRARIES} ${PCL_FEATURES_LIBRARIES}
  PRIVATE_DEPENDS ${PCL_TERRAIN_LZ4_LIBRARY}
  PKGCONFIG_REQUIRES pcl_terrain_common pcl_filters pcl_sample_consensus pcl_features)
# SIMD kernels are compiled for their instruction sets alone and chosen at run time.
set_source_files_properties(src/vote_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mbmi2")
set_source_files_properties(src/refine_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mpopcnt")
set_source_files_properties(src/vote_avx512.cpp PROPERTIES COMPILE_OPTIONS "-mavx512f;-mavx512bw;-mavx512vl;-mavx2;-mbmi2")
# File-local names that clash with another file's in a unity batch (pcl_terrain_batch_sources).
set_source_files_properties(src/dominant_plane.cpp src/hough_space_settings.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
