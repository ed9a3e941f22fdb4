# pytest (Debian's python3-pytest) on the Python module, one ctest entry per file.
if(NOT TARGET _pcl_terrain)
  return()
endif()
set(_env "PYTHONPATH=${PROJECT_BINARY_DIR}/python" "PCL_TERRAIN_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
foreach(pair "pcl_terrain_classify:pcl_terrain_classify" "pcl_terrain_stepfield_tool:pcl_terrain_stepfield"
             "pcl_terrain_map:pcl_terrain_map" "pcl_terrain_ground_tool:pcl_terrain_ground"
             "pcl_terrain_texton_tool:pcl_terrain_texton")
  string(REPLACE ":" ";" pair "${pair}")
  list(GET pair 0 target)
  list(GET pair 1 name)
  if(TARGET ${target})
    string(TOUPPER ${name} upper)
    list(APPEND _env "PCL_TERRAIN_TOOL_${upper}=$<TARGET_FILE:${target}>")
  endif()
endforeach()
foreach(file test_classify test_stepfield_driving test_batch test_ground test_map test_texton test_module)
  add_test(NAME python_${file}
    COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/${file}.py
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(python_${file} PROPERTIES LABELS python ENVIRONMENT "${_env}" TIMEOUT 300)
endforeach()
# The stubs (__init__.pyi) against the built module: mypy's stubtest, from Debian's python3-mypy
# (scripts/setup.sh installs it); without it, said at configure time and not run.
execute_process(COMMAND ${Python_EXECUTABLE} -c "import mypy.stubtest"
                RESULT_VARIABLE _stubtest_missing OUTPUT_QUIET ERROR_QUIET)
if(_stubtest_missing EQUAL 0)
  add_test(NAME python_stubtest
    COMMAND ${Python_EXECUTABLE} -m mypy.stubtest pcl_terrain
            --allowlist ${CMAKE_CURRENT_SOURCE_DIR}/stubtest_allowlist.txt
    WORKING_DIRECTORY ${PROJECT_BINARY_DIR}/python)
  set_tests_properties(python_stubtest PROPERTIES LABELS python TIMEOUT 300 ENVIRONMENT
                       "${_env};MYPY_CACHE_DIR=${PROJECT_BINARY_DIR}/mypy_cache")
else()
  message(STATUS "pcl_terrain: no mypy (python3-mypy): the Python stubs are not checked")
endif()
