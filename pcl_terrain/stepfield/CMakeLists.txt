# Stepfield terrain model (seed 003, section III A-B): heightfield, masked Sobel edges,
# grid Radon transform, block model, range-image preprocessing, block matching and the block map.
# Templates are instantiated in two TUs only (heightfield.cpp, grid_radon_segmenter.cpp,
# range_image_preprocessor.cpp): PCL headers are slow to compile on this machine.
pcl_terrain_add_module(stepfield
  SOURCES
    src/heightfield.cpp
    src/masked_sobel.cpp
    src/grid_pose.cpp
    src/offset_binner.cpp
    src/grid_radon_transform.cpp
    src/grid_regions.cpp
    src/grid_radon_segmenter.cpp
    src/block_terrain_model.cpp
    src/height_levels.cpp
    src/planar_pose.cpp
    src/block_matcher.cpp
    src/block_terrain_map.cpp
    src/block_terrain_extractor.cpp
    src/stepfield_record.cpp
  PUBLIC_DEPENDS pcl_terrain::common ${PCL_FILTERS_LIBRARIES}
  PKGCONFIG_REQUIRES pcl_terrain_common pcl_filters)
# The Radon transform's fast bins are written branch-free so that they vectorise; GCC does so only
# when a speculated float comparison may not trap. The flag changes no computed value.
set_source_files_properties(src/grid_radon_transform.cpp
  PROPERTIES COMPILE_OPTIONS "-fno-trapping-math")
