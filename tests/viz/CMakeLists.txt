pcl_terrain_add_test(test_viz
  SOURCES
    viz_test_scenes.cpp
    test_canvas.cpp
    test_histogram_view.cpp
    test_sorted_bins_view.cpp
    test_cloud_view.cpp
    test_accumulator_export.cpp
    test_volume_view.cpp
  DEPENDS pcl_terrain::viz
  LABELS viz)
vtk_module_autoinit(TARGETS test_viz MODULES ${VTK_LIBRARIES})

# The tool end to end, when it is built (apps are added before tests).
if(TARGET pcl_terrain_render)
  pcl_terrain_add_test(test_render_app
    SOURCES test_render_app.cpp viz_test_scenes.cpp
    DEPENDS pcl_terrain::viz
    LABELS viz)
  target_compile_definitions(test_render_app PRIVATE PCL_TERRAIN_RENDER_EXE="$<TARGET_FILE:pcl_terrain_render>")
  add_dependencies(test_render_app pcl_terrain_render)
  vtk_module_autoinit(TARGETS test_render_app MODULES ${VTK_LIBRARIES})
endif()

# The stepfield pictures, only when viz was built with them (the stepfield module and its scenes).
if(TARGET pcl_terrain_stepfield AND TARGET pcl_terrain_stepfield_scenes)
  pcl_terrain_add_test(test_viz_stepfield
    SOURCES test_stepfield_views.cpp
    DEPENDS pcl_terrain::viz pcl_terrain_stepfield_scenes nlohmann_json::nlohmann_json
    LABELS viz stepfield)
  vtk_module_autoinit(TARGETS test_viz_stepfield MODULES ${VTK_LIBRARIES})
  if(TARGET pcl_terrain_stepfield_tool)
    target_compile_definitions(test_viz_stepfield PRIVATE PCL_TERRAIN_STEPFIELD_EXE="$<TARGET_FILE:pcl_terrain_stepfield_tool>")
    add_dependencies(test_viz_stepfield pcl_terrain_stepfield_tool)
  endif()
endif()
