pcl_terrain_add_test(test_common
  SOURCES test_cloud_io.cpp test_pcd_writer.cpp test_sensor_mount.cpp test_pcd_reader.cpp test_input_files.cpp test_shared_data_io.cpp test_number_text.cpp test_safe_input.cpp test_enum_names.cpp test_las_io.cpp test_las_guards.cpp test_las_layout.cpp test_geotiff_writer.cpp test_pose_file.cpp test_ply_reader.cpp test_degenerate_cloud.cpp test_json_number.cpp
  DEPENDS pcl_terrain::common ${PCL_IO_LIBRARIES} GTest::gmock
  LABELS common)
# The GeoTIFF writer's test reads the files back through GDAL itself.
if(GDAL_FOUND)
  target_link_libraries(test_common PRIVATE GDAL::GDAL)
  target_compile_definitions(test_common PRIVATE PCL_TERRAIN_HAVE_GDAL)
endif()
