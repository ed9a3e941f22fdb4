# The Python module pcl_terrain (pybind11 from Debian): the library's pipelines on NumPy arrays.
# Built into ${build}/python/pcl_terrain (importable with PYTHONPATH=${build}/python), installed into
# ${prefix}/lib/python3/dist-packages/pcl_terrain (Debian's site directory layout).
set(_extension _pcl_terrain)
# NO_EXTRAS: no link-time optimisation of the bindings (their link alone was 22 s of CPU in a
# clean build, issue 28; the work happens in the libraries, which are optimised as ever) and no
# strip (the Debian package strips). Symbols stay hidden, as pybind11 asks.
pybind11_add_module(${_extension} NO_EXTRAS
  src/module.cpp
  src/arrays.cpp
  src/keywords.cpp
  src/bind_io.cpp
  src/bind_hough.cpp
  src/bind_stepfield.cpp
  src/bind_ground.cpp
  src/bind_map.cpp
  src/bind_texton.cpp)
target_compile_options(${_extension} PRIVATE ${PCL_TERRAIN_COMPILE_OPTIONS})
# GCC 12 reports Eigen's move of a 4x4 matrix inside pybind11/eigen.h's type caster as "may be
# used uninitialized" once the bindings are not link-time optimised: a false positive in
# third-party code inlined into ours.
target_compile_options(${_extension} PRIVATE -Wno-maybe-uninitialized)
pcl_terrain_batch_sources(${_extension})
target_link_libraries(${_extension} PRIVATE pcl_terrain_options pcl_terrain_options_stepfield pcl_terrain::ground
                      pcl_terrain::stepfield pcl_terrain::driving
                      pcl_terrain_options_texton pcl_terrain::texton)
set(_package_dir ${PROJECT_BINARY_DIR}/python/pcl_terrain)
set_target_properties(${_extension} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${_package_dir})
foreach(f __init__.py __init__.pyi py.typed)
  configure_file(pcl_terrain/${f} ${_package_dir}/${f} COPYONLY)
endforeach()
set(PCL_TERRAIN_PYTHON_DIR ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages CACHE STRING
    "Where the pcl_terrain Python package is installed, relative to the prefix")
# The installed extension finds the installed libraries from its own place.
file(RELATIVE_PATH _to_lib /prefix/${PCL_TERRAIN_PYTHON_DIR}/pcl_terrain /prefix/${CMAKE_INSTALL_LIBDIR})
set_target_properties(${_extension} PROPERTIES INSTALL_RPATH "$ORIGIN/${_to_lib}")
install(TARGETS ${_extension} LIBRARY DESTINATION ${PCL_TERRAIN_PYTHON_DIR}/pcl_terrain COMPONENT python)
install(FILES pcl_terrain/__init__.py pcl_terrain/__init__.pyi pcl_terrain/py.typed
        DESTINATION ${PCL_TERRAIN_PYTHON_DIR}/pcl_terrain COMPONENT python)
