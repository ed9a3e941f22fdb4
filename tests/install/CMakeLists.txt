# Installs the build into a temporary prefix and builds a tiny downstream project against it,
# exactly as a user would (it checks the installed tool too, so it needs the apps).
if(NOT TARGET pcl_terrain_classify)
  return()
endif()
# find_package(pcl_terrain COMPONENTS hough) + pcl_terrain::hough; with the driving module also
# pcl_terrain::driving and its installed data files.
add_test(NAME install_and_build_downstream
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_test
    -DDOWNSTREAM_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/downstream
    -DSAMPLES=${PROJECT_SOURCE_DIR}/samples
    -DWITH_DRIVING=$<IF:$<TARGET_EXISTS:pcl_terrain_driving>,ON,OFF>
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_install_test.cmake)
# COST: the two slowest tests of the suite (30 s each) start first, so that a fresh build's ctest,
# which has no timing history, does not end waiting on them alone.
set_tests_properties(install_and_build_downstream PROPERTIES LABELS install TIMEOUT 600
  COST 1000 RESOURCE_LOCK pcl_terrain_install)

# The Debian package (cpack -G DEB) installs with dpkg and a downstream project builds against it.
add_test(NAME deb_package_installs_and_builds_downstream
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/deb_test
    -DDOWNSTREAM_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/downstream
    -DWITH_DRIVING=$<IF:$<TARGET_EXISTS:pcl_terrain_driving>,ON,OFF>
    -DWITH_PYTHON=$<IF:$<TARGET_EXISTS:_pcl_terrain>,ON,OFF>
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_deb_test.cmake)
# Not at the same time as the prefix install test (both install the build tree): a lock, not
# RUN_SERIAL, so that the other tests go on beside it (they run from the build tree, whose
# binaries, plugins and Python module are found before anything installed in /usr).
set_tests_properties(deb_package_installs_and_builds_downstream PROPERTIES LABELS install TIMEOUT 900
  SKIP_RETURN_CODE 77 COST 900 RESOURCE_LOCK pcl_terrain_install)
