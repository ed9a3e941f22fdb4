# Helpers that keep every module, test and benchmark declared the same way.

# Warnings and floating-point rules shared by every target.
# -ffp-contract=off: the fast voting kernels must give accumulators identical to the literal
# reference, so no compiler may fuse a multiply and an add behind our back.
# No -march=native: Debian's PCL is built without it and Eigen alignment would mismatch.
set(PCL_TERRAIN_COMPILE_OPTIONS -Wall -Wextra -Wno-unused-parameter -ffp-contract=off)

# pcl_terrain_batch_sources(TARGET): a unity build in batches of 8 files (PCL_TERRAIN_UNITY_BUILD).
# Nearly every file parses PCL's, Eigen's and the standard library's headers, 3-4 s of a 4-6 s
# compile: in batches they are parsed once per 8 files, which halved the libraries' CPU time
# (issue 28). A file whose file-local names clash with another's is marked
# SKIP_UNITY_BUILD_INCLUSION in its module; files with their own compile options (the AVX2/AVX-512
# kernels) are left out by CMake itself.
function(pcl_terrain_batch_sources target)
  set_target_properties(${target} PROPERTIES UNITY_BUILD ${PCL_TERRAIN_UNITY_BUILD} UNITY_BUILD_BATCH_SIZE 8)
endfunction()

# pcl_terrain_add_module(NAME SOURCES ... PUBLIC_DEPENDS ... PRIVATE_DEPENDS ... PKGCONFIG_REQUIRES ...)
# Creates pcl_terrain_<NAME>, alias pcl_terrain::<NAME>, with include dir <NAME>/include; shared or
# static as BUILD_SHARED_LIBS says (SONAME libpcl_terrain_<NAME>.so.MAJOR.MINOR: before 1.0 every
# minor version may change the ABI), and a pkg-config file pcl_terrain_<NAME>.pc whose Requires are
# PKGCONFIG_REQUIRES (the public dependencies' pkg-config names) and whose extra flags are
# PKGCONFIG_CFLAGS / PKGCONFIG_LIBS (for dependencies without a .pc file, VTK 9).
function(pcl_terrain_add_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPENDS;PRIVATE_DEPENDS;PKGCONFIG_REQUIRES;PKGCONFIG_CFLAGS;PKGCONFIG_LIBS" ${ARGN})
  set(target pcl_terrain_${name})
  add_library(${target} ${ARG_SOURCES})
  add_library(pcl_terrain::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME pcl_terrain_${name}
    VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_options(${target} PRIVATE ${PCL_TERRAIN_COMPILE_OPTIONS})
  pcl_terrain_batch_sources(${target})
  target_link_libraries(${target} PUBLIC ${ARG_PUBLIC_DEPENDS} PRIVATE ${ARG_PRIVATE_DEPENDS})
  # Debian's split: the shared library in libs (libpcl-terrain<abi>), its .so link, static
  # archive and headers in dev (libpcl-terrain-dev).
  install(TARGETS ${target} EXPORT pcl_terrain-targets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT libs NAMELINK_COMPONENT dev)
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT dev
    PATTERN "*.in" EXCLUDE)
  set_property(GLOBAL APPEND PROPERTY PCL_TERRAIN_COMPONENTS ${name})
  # pkg-config: for a static library its private dependencies must be named too.
  string(REPLACE ";" " " PC_REQUIRES "${ARG_PKGCONFIG_REQUIRES}")
  string(REPLACE ";" " " PC_CFLAGS "${ARG_PKGCONFIG_CFLAGS}")
  string(REPLACE ";" " " PC_LIBS "${ARG_PKGCONFIG_LIBS}")
  set(PC_NAME ${target})
  file(RELATIVE_PATH PC_UP_TO_PREFIX /prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig /prefix)
  set(PC_DESCRIPTION "pcl_terrain ${name} module (terrain classification for PCL)")
  set(PC_LIBS_PRIVATE "")
  if(NOT BUILD_SHARED_LIBS)
    set(PC_LIBS_PRIVATE "Libs.private: -lstdc++ -lm")
  endif()
  configure_file(${PROJECT_SOURCE_DIR}/cmake/pcl_terrain_module.pc.in ${PROJECT_BINARY_DIR}/pkgconfig/${target}.pc @ONLY)
  install(FILES ${PROJECT_BINARY_DIR}/pkgconfig/${target}.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig
    COMPONENT dev)
endfunction()

# pcl_terrain_add_tool_plugin(TOOL BINARY SUFFIX SOURCES ... DEPENDS ...)
# What only some runs of TOOL need: a plugin lib<BINARY>_<SUFFIX>.so beside the tool (installed in
# <libdir>/pcl_terrain), which the tool dlopens the first time it is needed (apps/common
# tool_plugin.h). The tool's own headers and the DEPENDS; --no-undefined: every symbol resolved at
# link time, none expected from the executable (which exports none).
function(pcl_terrain_add_tool_plugin tool binary suffix)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
  set(_plugin ${tool}_${suffix})
  add_library(${_plugin} MODULE ${ARG_SOURCES})
  target_compile_options(${_plugin} PRIVATE ${PCL_TERRAIN_COMPILE_OPTIONS})
  target_include_directories(${_plugin} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${_plugin} PRIVATE ${ARG_DEPENDS})
  target_link_options(${_plugin} PRIVATE -Wl,--no-undefined)
  set_target_properties(${_plugin} PROPERTIES OUTPUT_NAME ${binary}_${suffix}
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  add_dependencies(${tool} ${_plugin})
  install(TARGETS ${_plugin} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/pcl_terrain COMPONENT tools)
endfunction()

# pcl_terrain_add_app(NAME SOURCES ... DEPENDS ... [OUTPUT_NAME binary]
#                     [VIZ_DEFINITION MACRO [VIZ_SOURCES ...]])
# OUTPUT_NAME: the installed binary's name where the target cannot take it (a module's library owns
# it). VIZ_DEFINITION: pictures that need the optional viz module; when it is built the tool is
# compiled with MACRO defined, else it builds without pictures and says so in its --help.
# VIZ_SOURCES: the drawing code, built into the tool's picture plugin lib<binary>_pictures.so
# (pcl_terrain_add_tool_plugin), which alone links viz and VTK's rendering, loaded only when a
# picture is asked for: linked, VTK's rendering, OpenGL and X11 were loaded on every run (issue
# 28). The plugin registers VTK's object factories (FreeType text, the off-screen window), which
# the pictures' labels need.
function(pcl_terrain_add_app name)
  cmake_parse_arguments(ARG "" "OUTPUT_NAME;VIZ_DEFINITION" "SOURCES;DEPENDS;VIZ_SOURCES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_compile_options(${name} PRIVATE ${PCL_TERRAIN_COMPILE_OPTIONS})
  pcl_terrain_batch_sources(${name})
  target_link_libraries(${name} PRIVATE ${ARG_DEPENDS})
  set(_binary ${name})
  if(ARG_OUTPUT_NAME)
    set_target_properties(${name} PROPERTIES OUTPUT_NAME ${ARG_OUTPUT_NAME})
    set(_binary ${ARG_OUTPUT_NAME})
  endif()
  if(pcl_terrain::viz IN_LIST ARG_DEPENDS)
    vtk_module_autoinit(TARGETS ${name} MODULES ${VTK_LIBRARIES})
  endif()
  if(ARG_VIZ_DEFINITION AND TARGET pcl_terrain_viz)
    target_compile_definitions(${name} PRIVATE ${ARG_VIZ_DEFINITION})
    if(ARG_VIZ_SOURCES)
      pcl_terrain_add_tool_plugin(${name} ${_binary} pictures
        SOURCES ${ARG_VIZ_SOURCES} DEPENDS ${ARG_DEPENDS} pcl_terrain::viz)
      target_compile_definitions(${name}_pictures PRIVATE ${ARG_VIZ_DEFINITION})
      vtk_module_autoinit(TARGETS ${name}_pictures MODULES ${VTK_LIBRARIES})
    endif()
  endif()
  install(TARGETS ${name} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT tools)
endfunction()

# pcl_terrain_add_test(NAME SOURCES ... DEPENDS ... [LABELS ...])
# One GoogleTest executable per module; every test case is registered with ctest.
function(pcl_terrain_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  pcl_terrain_batch_sources(${name})
  # Test code is built for the compiler's time, not its speed: -O1 (after Release's -O3, so it
  # wins) halves what GoogleTest's macros and the test fixtures cost to optimise; the libraries
  # and tools under test keep their own flags, and no test is timed (issue 28).
  target_compile_options(${name} PRIVATE ${PCL_TERRAIN_COMPILE_OPTIONS} -O1)
  target_link_libraries(${name} PRIVATE ${ARG_DEPENDS} pcl_terrain_test_support GTest::gtest_main)
  gtest_discover_tests(${name}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    PROPERTIES LABELS "${ARG_LABELS}" ENVIRONMENT "PCL_TERRAIN_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
    DISCOVERY_TIMEOUT 60)
endfunction()

# pcl_terrain_add_benchmark(NAME SOURCES ... DEPENDS ...): built, never run by ctest.
function(pcl_terrain_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_compile_options(${name} PRIVATE ${PCL_TERRAIN_COMPILE_OPTIONS})
  target_link_libraries(${name} PRIVATE ${ARG_DEPENDS} pcl_terrain_test_support benchmark::benchmark)
endfunction()

# pcl_terrain_add_module_subdirectory(DIR MODULE): adds DIR when it holds a CMakeLists.txt and
# MODULE is empty or one of the optional modules being built (PCL_TERRAIN_OPTIONAL_MODULES). A
# macro, so that DIR's scope is a child of the caller's, as with add_subdirectory itself.
macro(pcl_terrain_add_module_subdirectory _pt_dir _pt_module)
  if(("${_pt_module}" STREQUAL "" OR "${_pt_module}" IN_LIST PCL_TERRAIN_OPTIONAL_MODULES)
     AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${_pt_dir}/CMakeLists.txt)
    add_subdirectory(${_pt_dir})
  endif()
endmacro()
