# Google Benchmark programs: built with PCL_TERRAIN_BUILD_BENCHMARKS, never run by ctest.
# bench_hough_voting also times PCL's RANSAC plane fit as the baseline, hence the PCL libraries.
set(_bench_hough_deps pcl_terrain::hough ${PCL_SEGMENTATION_LIBRARIES} ${PCL_SAMPLE_CONSENSUS_LIBRARIES})
# HoughPlaneClassifier::classify is benchmarked only when the hough library compiles its
# instantiation; the level + vote + peaks breakdown at 45 deg is always there.
get_target_property(_hough_sources pcl_terrain_hough SOURCES)
if("src/hough_plane_classifier.cpp" IN_LIST _hough_sources)
  set(_bench_hough_classifier 1)
else()
  set(_bench_hough_classifier 0)
endif()
pcl_terrain_add_benchmark(bench_hough_voting
  SOURCES bench_hough_voting.cpp
  DEPENDS ${_bench_hough_deps})
target_include_directories(bench_hough_voting PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(bench_hough_voting PRIVATE
  PCL_TERRAIN_BENCH_CLASSIFIER=${_bench_hough_classifier})
# Simulator frame time per sensor and scene (issue 3).
if(TARGET pcl_terrain_sim)
  pcl_terrain_add_benchmark(bench_sim SOURCES bench_sim.cpp DEPENDS pcl_terrain::sim)
endif()
# Texton classifier: image -> histogram and training time (issue 7).
if(TARGET pcl_terrain_texton)
  pcl_terrain_add_benchmark(bench_texton SOURCES bench_texton.cpp DEPENDS pcl_terrain::texton)
endif()
# Block terrain map: brute-force matching of two 20x20 block models plus merge (issue 6).
if(TARGET pcl_terrain_stepfield)
  pcl_terrain_add_benchmark(bench_block_map SOURCES bench_block_map.cpp DEPENDS pcl_terrain::stepfield)
  # One stepfield frame of samples/map, the drive into a block map, and the Radon transform beside
  # its pre-issue-28 reference (issue 28); samples/map is read beside the source.
  pcl_terrain_add_benchmark(bench_stepfield SOURCES bench_stepfield.cpp DEPENDS pcl_terrain::stepfield)
  target_compile_definitions(bench_stepfield PRIVATE PCL_TERRAIN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
# The C++ half of the Python overhead measurement (bench_python_call.py runs it beside the Python call).
pcl_terrain_add_benchmark(bench_python_call SOURCES bench_python_call.cpp DEPENDS pcl_terrain::hough)
# Whole-scan ground segmentation against PCL's ProgressiveMorphologicalFilter and RANSAC plane (issue 12).
if(TARGET pcl_terrain_sim)
  pcl_terrain_add_benchmark(bench_ground
    SOURCES bench_ground.cpp ../ground/ground_scenes.cpp
    DEPENDS pcl_terrain::ground pcl_terrain::sim ${PCL_SEGMENTATION_LIBRARIES} ${PCL_SAMPLE_CONSENSUS_LIBRARIES}
            ${PCL_IO_LIBRARIES})
  target_include_directories(bench_ground PRIVATE ${PCL_INCLUDE_DIRS} ${CMAKE_CURRENT_SOURCE_DIR}/..)
endif()
# TraversabilityMap: integration speed beside the segmentation, memory over a drive, accuracy (issue 27).
if(TARGET pcl_terrain_sim)
  pcl_terrain_add_benchmark(bench_map
    SOURCES bench_map.cpp bench_map_accuracy.cpp bench_map_marsyard.cpp ../ground/map_drive.cpp
            ../ground/ground_scenes.cpp
    DEPENDS pcl_terrain::ground pcl_terrain::sim)
  target_include_directories(bench_map PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
  # The Mars-yard DEM is read in place from ../shared/data (test::sharedDataPath).
endif()
# The ISPRS airborne samples: the survey preset beside PCL's ProgressiveMorphologicalFilter (issue 12).
pcl_terrain_add_benchmark(bench_ground_isprs
  SOURCES bench_ground_isprs.cpp
  DEPENDS pcl_terrain::ground ${PCL_SEGMENTATION_LIBRARIES})
target_include_directories(bench_ground_isprs PRIVATE ${PCL_INCLUDE_DIRS} ${CMAKE_CURRENT_SOURCE_DIR}/..)
