# The scenes come from the simulator, the tests' one scene generator.
if(NOT TARGET pcl_terrain_sim)
  message(STATUS "tests/viz: not built, its scenes need the sim module")
  return()
endif()
pcl_terrain_add_test(test_viz
  SOURCES
    viz_test_scenes.cpp
    test_canvas.cpp
    test_histogram_view.cpp
    test_sorted_bins_view.cpp
    test_cloud_view.cpp
    test_accumulator_export.cpp
    test_volume_view.cpp
    test_traversability_map_view.cpp
  DEPENDS pcl_terrain::viz pcl_terrain::sim
  LABELS viz)
vtk_module_autoinit(TARGETS test_viz MODULES ${VTK_LIBRARIES})

# The stepfield pictures, only when viz was built with them (the stepfield module and its scenes).
if(TARGET pcl_terrain_stepfield AND TARGET pcl_terrain_stepfield_scenes)
  pcl_terrain_add_test(test_viz_stepfield
    SOURCES test_stepfield_views.cpp
    DEPENDS pcl_terrain::viz pcl_terrain_stepfield_scenes nlohmann_json::nlohmann_json ${PCL_IO_LIBRARIES}
    LABELS viz stepfield)
  vtk_module_autoinit(TARGETS test_viz_stepfield MODULES ${VTK_LIBRARIES})
endif()
