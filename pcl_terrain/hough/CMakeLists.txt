pcl_terrain_add_module(hough
  SOURCES
    src/hough_space_parameters.cpp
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
    src/ground_segmentation_settings.cpp
    src/polar_zone_layout.cpp
    src/ground_cell.cpp
    src/traversability_grid.cpp
    src/ground_surface.cpp
    src/ground_seed.cpp
    src/ground_cell_fit.cpp
    src/ground_cell_classes.cpp
    src/ground_segmenter.cpp
    src/ground_height_grid.cpp
    src/hough_ground_segmentation.cpp
    src/ground_record.cpp
    src/plane_hough_space.cpp
    src/vote_dispatch.cpp
    src/vote_reference.cpp
    src/vote_portable.cpp
    src/vote_avx2.cpp
    src/vote_avx512.cpp
  PUBLIC_DEPENDS pcl_terrain::common ${PCL_FILTERS_LIBRARIES} ${PCL_SAMPLE_CONSENSUS_LIBRARIES} ${PCL_FEATURES_LIBRARIES}
  PKGCONFIG_REQUIRES pcl_terrain_common pcl_filters pcl_sample_consensus pcl_features)
# SIMD kernels are compiled for their instruction sets alone and chosen at run time.
set_source_files_properties(src/vote_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mbmi2")
set_source_files_properties(src/vote_avx512.cpp PROPERTIES COMPILE_OPTIONS "-mavx512f;-mavx512bw;-mavx512vl;-mavx2;-mbmi2")
# The ground segmentation's per-point loops (levelling, binning, residuals) are written branch-free
# so that they vectorise; GCC does so only when sqrt need not set errno and a speculated float
# operation may not trap. Neither flag changes a computed value (the kernels' files are unaffected).
set_source_files_properties(src/ground_segmenter.cpp src/ground_surface.cpp src/ground_cell_fit.cpp
  PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math")
