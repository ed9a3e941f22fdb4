# The cell classes, and HoughGroundSegmentation on the real scans of ../shared/data (those skip
# when the folder is absent).
pcl_terrain_add_test(test_ground
  SOURCES test_ground_cell.cpp test_ground_real_data.cpp test_dtm_raster.cpp
  DEPENDS pcl_terrain::ground ${PCL_SEGMENTATION_LIBRARIES} ${PCL_SAMPLE_CONSENSUS_LIBRARIES}
  LABELS ground real_data)

# HoughGroundSegmentation on synthetic lidar64 scans (needs the simulator).
if(TARGET pcl_terrain_sim)
  pcl_terrain_add_test(test_ground_segmentation
    SOURCES test_hough_ground_segmentation.cpp ground_scenes.cpp
    DEPENDS pcl_terrain::ground pcl_terrain::sim
    LABELS ground)
  # TraversabilityMap over simulated drives (poses and ground heights known).
  pcl_terrain_add_test(test_traversability_map
    SOURCES test_traversability_map.cpp test_map_writers.cpp map_drive.cpp ground_scenes.cpp
    DEPENDS pcl_terrain::ground pcl_terrain::sim ${PCL_IO_LIBRARIES}
    LABELS ground)
  # The GeoTIFF is read back through GDAL itself.
  if(GDAL_FOUND)
    target_link_libraries(test_traversability_map PRIVATE GDAL::GDAL)
    target_compile_definitions(test_traversability_map PRIVATE PCL_TERRAIN_HAVE_GDAL)
  endif()
endif()
