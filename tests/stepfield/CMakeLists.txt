# Synthetic stepfields shared by the stepfield tests and the Table I evaluation.
add_library(pcl_terrain_stepfield_scenes STATIC stepfield_scene.cpp)
target_include_directories(pcl_terrain_stepfield_scenes PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pcl_terrain_stepfield_scenes PUBLIC pcl_terrain::stepfield pcl_terrain_test_support)
target_compile_options(pcl_terrain_stepfield_scenes PRIVATE ${PCL_TERRAIN_COMPILE_OPTIONS})

pcl_terrain_add_test(test_stepfield
  SOURCES
    test_heightfield.cpp
    test_masked_sobel.cpp
    test_grid_radon_transform.cpp
    test_offset_binner.cpp
    test_grid_radon_segmenter.cpp
    test_block_terrain_model.cpp
    test_block_matcher.cpp
    test_stepfield_record.cpp
  DEPENDS pcl_terrain::stepfield pcl_terrain_stepfield_scenes
  LABELS stepfield)

# Table I and grid-recovery evaluation over many simulated frames (not a ctest test).
add_executable(eval_stepfield eval_stepfield.cpp)
target_compile_options(eval_stepfield PRIVATE ${PCL_TERRAIN_COMPILE_OPTIONS})
target_link_libraries(eval_stepfield PRIVATE pcl_terrain_stepfield_scenes ${PCL_IO_LIBRARIES})

# With the sim module: the same evaluation on its stepfield scene and SR-3000 model, and the tests
# on its frames: the issue #6 traverse (BlockTerrainExtractor + BlockTerrainMap) and the
# range-image preprocessor (flying pixels the simulator labels).
if(TARGET pcl_terrain_sim)
  add_executable(eval_sim_stepfield eval_sim_stepfield.cpp)
  target_compile_options(eval_sim_stepfield PRIVATE ${PCL_TERRAIN_COMPILE_OPTIONS})
  target_link_libraries(eval_sim_stepfield PRIVATE pcl_terrain::stepfield pcl_terrain::sim)
  pcl_terrain_add_test(test_stepfield_sim
    SOURCES test_block_map_traverse.cpp test_range_image_preprocessor.cpp
    DEPENDS pcl_terrain::stepfield pcl_terrain::sim
    LABELS stepfield)
endif()
