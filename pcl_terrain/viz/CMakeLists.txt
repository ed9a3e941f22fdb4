# viz: the only module that links VTK, so core users never inherit VTK or X11.
# Component names as Debian's vtk-9.1 spells them. RenderingFreeType draws text into memory (no GL);
# RenderingOpenGL2 is the GLX back end the volumetric view needs.
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel
  FiltersCore FiltersGeneral FiltersGeometry FiltersModeling FiltersSources
  ImagingCore IOImage IOXML
  RenderingCore RenderingFreeType RenderingAnnotation RenderingOpenGL2)
find_package(X11 REQUIRED)
# VTK 9 ships no pkg-config files: the viz .pc names VTK's include directory and libraries itself.
set(PCL_TERRAIN_VIZ_VTK_LIBS "")
foreach(l ${VTK_LIBRARIES})
  string(REGEX REPLACE "^VTK::" "-lvtk" l ${l})
  list(APPEND PCL_TERRAIN_VIZ_VTK_LIBS ${l}-${VTK_MAJOR_VERSION}.${VTK_MINOR_VERSION})
endforeach()
set(_viz_pc_requires pcl_terrain_ground)
if(TARGET pcl_terrain_stepfield)
  list(APPEND _viz_pc_requires pcl_terrain_stepfield)
endif()

pcl_terrain_add_module(viz
  SOURCES
    src/canvas.cpp
    src/axis_ticks.cpp
    src/image_io.cpp
    src/display.cpp
    src/view_settings.cpp
    src/decision_overlay.cpp
    src/color_bar.cpp
    src/histogram_view.cpp
    src/sorted_bins_view.cpp
    src/cloud_view.cpp
    src/volume_view.cpp
    src/accumulator_export.cpp
    src/traversability_view.cpp
    src/traversability_map_view.cpp
  PUBLIC_DEPENDS pcl_terrain::ground ${VTK_LIBRARIES}
  # A plain library path, not the X11::X11 target: the static library's link interface is exported,
  # and a path needs no find_dependency(X11) in pcl_terrain-config.cmake.
  PRIVATE_DEPENDS ${X11_X11_LIB}
  PKGCONFIG_REQUIRES ${_viz_pc_requires}
  PKGCONFIG_CFLAGS -I${VTK_PREFIX_PATH}/include/vtk-${VTK_MAJOR_VERSION}.${VTK_MINOR_VERSION}
  PKGCONFIG_LIBS ${PCL_TERRAIN_VIZ_VTK_LIBS})
target_include_directories(pcl_terrain_viz SYSTEM PRIVATE ${X11_X11_INCLUDE_PATH})
# Registers the FreeType text renderer and the OpenGL factories VTK's object factories need.
vtk_module_autoinit(TARGETS pcl_terrain_viz MODULES ${VTK_LIBRARIES})

# The stepfield pictures (seed 003) only when that module is built: it is optional, and viz must
# build without it. PCL_TERRAIN_OPTIONAL_MODULES lists stepfield before viz so the target exists here.
if(TARGET pcl_terrain_stepfield)
  target_sources(pcl_terrain_viz PRIVATE src/grid_map_layout.cpp src/stepfield_map_views.cpp src/accumulator_view.cpp)
  target_link_libraries(pcl_terrain_viz PUBLIC pcl_terrain::stepfield)
  target_compile_definitions(pcl_terrain_viz PUBLIC PCL_TERRAIN_VIZ_HAS_STEPFIELD)
endif()
# Each view file has its own margins under the same names (kLeft, kRight, ...): no batches.
set_target_properties(pcl_terrain_viz PROPERTIES UNITY_BUILD OFF)
