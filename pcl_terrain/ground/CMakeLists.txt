# Whole-scan ground segmentation (polar cells, a Hough-seeded ground, outward growth) and its
# records. Built on the hough module's plane Hough space; nothing in hough depends on it.
pcl_terrain_add_module(ground
  SOURCES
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
    src/ground_grid_fill.cpp
    src/ground_grid_opening.cpp
    src/ground_morphology.cpp
    src/hough_ground_segmentation.cpp
    src/ground_record.cpp
    src/traversability_map_settings.cpp
    src/traversability_map.cpp
    src/map_fusion.cpp
    src/map_derived_layers.cpp
    src/map_server_writer.cpp
    src/map_cells_writer.cpp
    src/dtm_raster.cpp
  PUBLIC_DEPENDS pcl_terrain::hough
  PKGCONFIG_REQUIRES pcl_terrain_hough)
# The ground segmentation's per-point loops (levelling, binning, residuals) are written branch-free
# so that they vectorise; GCC does so only when sqrt need not set errno and a speculated float
# operation may not trap. Neither flag changes a computed value.
set_source_files_properties(src/ground_segmenter.cpp src/ground_surface.cpp src/ground_cell_fit.cpp
  src/map_fusion.cpp src/ground_grid_opening.cpp
  PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math")
# File-local names that clash with another file's in a unity batch (pcl_terrain_batch_sources).
set_source_files_properties(src/map_fusion.cpp src/traversability_map.cpp src/traversability_map_settings.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
