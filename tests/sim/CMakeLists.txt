pcl_terrain_add_test(test_sim
  SOURCES test_sensor_geometry.cpp test_labels.cpp test_scene_label.cpp test_scenes.cpp
          test_height_field.cpp test_dem_truth.cpp test_dem_io.cpp
          test_manifest_record.cpp
  DEPENDS pcl_terrain::sim
  LABELS sim)
# The GeoTIFF tests write their inputs with GDAL, so they exist only in a build that reads them.
if(GDAL_FOUND)
  target_link_libraries(test_sim PRIVATE GDAL::GDAL)
  target_compile_definitions(test_sim PRIVATE PCL_TERRAIN_HAVE_GDAL)
endif()
