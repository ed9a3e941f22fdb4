# (fuzz_json_inputs.cpp includes the classify record for every target, hence hough in each DEPENDS.)
# libFuzzer harnesses (PCL_TERRAIN_FUZZ=ON, clang; scripts/fuzz.sh builds and runs them): each reader
# of the tools and the parse-then-compute path of each tool's main input. Seeds in corpus/<harness>/.
if(NOT PCL_TERRAIN_FUZZ)
  return()
endif()
function(pcl_terrain_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS;DEFINITIONS;INCLUDES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${name} PRIVATE ${ARG_DEFINITIONS})
  target_include_directories(${name} PRIVATE ${ARG_INCLUDES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPENDS})
endfunction()

foreach(format pcd ply bin npy las)
  set(_extra "")
  set(_deps pcl_terrain::hough)
  if(format STREQUAL "las")
    list(APPEND _extra FUZZ_WITH_LAS_FILE)  # also every field, the CRS and the classified copy
  endif()
  if(TARGET pcl_terrain_stepfield)
    list(APPEND _extra FUZZ_WITH_STEPFIELD)  # append: a set() here dropped fuzz_las's FUZZ_WITH_LAS_FILE
    list(APPEND _deps pcl_terrain::stepfield)
  endif()
  pcl_terrain_add_fuzzer(fuzz_${format} SOURCES fuzz_cloud.cpp DEPENDS ${_deps}
                         DEFINITIONS FUZZ_EXTENSION=".${format}" ${_extra})
endforeach()
pcl_terrain_add_fuzzer(fuzz_classify_record SOURCES fuzz_json_inputs.cpp DEPENDS pcl_terrain::hough
                       DEFINITIONS FUZZ_TARGET_CLASSIFY_RECORD=1)
if(TARGET pcl_terrain_driving)
  pcl_terrain_add_fuzzer(fuzz_rules SOURCES fuzz_json_inputs.cpp DEPENDS pcl_terrain::driving pcl_terrain::hough
                         DEFINITIONS FUZZ_TARGET_RULES=1)
  pcl_terrain_add_fuzzer(fuzz_detectors SOURCES fuzz_json_inputs.cpp DEPENDS pcl_terrain::driving pcl_terrain::hough
                         DEFINITIONS FUZZ_TARGET_DETECTORS=1)
  pcl_terrain_add_fuzzer(fuzz_side_files SOURCES fuzz_json_inputs.cpp ${PROJECT_SOURCE_DIR}/apps/pcl_terrain_map/operator_files.cpp
                         DEPENDS pcl_terrain::hough nlohmann_json::nlohmann_json
                         INCLUDES ${PROJECT_SOURCE_DIR}/apps/pcl_terrain_map DEFINITIONS FUZZ_TARGET_SIDE_FILES=1)
endif()
if(TARGET pcl_terrain_sim)
  pcl_terrain_add_fuzzer(fuzz_manifest SOURCES fuzz_json_inputs.cpp ${PROJECT_SOURCE_DIR}/apps/pcl_terrain_eval/manifest.cpp
                         DEPENDS pcl_terrain::hough INCLUDES ${PROJECT_SOURCE_DIR}/apps/pcl_terrain_eval
                         DEFINITIONS FUZZ_TARGET_MANIFEST=1)
  pcl_terrain_add_fuzzer(fuzz_dataset_spec SOURCES fuzz_json_inputs.cpp ${PROJECT_SOURCE_DIR}/apps/pcl_terrain_simulate/dataset_spec.cpp
                         DEPENDS pcl_terrain::sim pcl_terrain::hough INCLUDES ${PROJECT_SOURCE_DIR}/apps/pcl_terrain_simulate
                         DEFINITIONS FUZZ_TARGET_DATASET_SPEC=1)
endif()
if(TARGET pcl_terrain_texton)
  pcl_terrain_add_fuzzer(fuzz_image SOURCES fuzz_texton_inputs.cpp DEPENDS pcl_terrain::texton
                         DEFINITIONS FUZZ_TARGET_IMAGE=1)
  pcl_terrain_add_fuzzer(fuzz_texton_model SOURCES fuzz_texton_inputs.cpp DEPENDS pcl_terrain::texton
                         DEFINITIONS FUZZ_TARGET_MODEL=1)
endif()
pcl_terrain_add_fuzzer(fuzz_poses SOURCES fuzz_poses.cpp DEPENDS pcl_terrain::common)
if(TARGET pcl_terrain_sim)
  pcl_terrain_add_fuzzer(fuzz_dem SOURCES fuzz_dem.cpp DEPENDS pcl_terrain::sim)
endif()
