# Range-sensor scene simulator: labelled organised clouds, the ground truth for tests and evaluation.
pcl_terrain_add_module(sim
  SOURCES
    src/dem_geotiff.cpp
    src/dem_io.cpp
    src/dem_truth.cpp
    src/height_field.cpp
    src/manifest_record.cpp
    src/primitive.cpp
    src/scene.cpp
    src/scene_label.cpp
    src/scene_library.cpp
    src/scenes_indoor.cpp
    src/scenes_outdoor.cpp
    src/scenes_planetary.cpp
    src/sensor_model.cpp
    src/simulator.cpp
    src/stepfield.cpp
  PUBLIC_DEPENDS pcl_terrain::common
  PKGCONFIG_REQUIRES pcl_terrain_common)
# GeoTIFF DEMs only when GDAL is there (Debian's libgdal-dev); without it loadDem() says so.
if(GDAL_FOUND)
  target_include_directories(pcl_terrain_sim SYSTEM PRIVATE ${GDAL_INCLUDE_DIR})
  target_compile_definitions(pcl_terrain_sim PRIVATE PCL_TERRAIN_HAVE_GDAL)
endif()
# File-local names that clash with another file's in a unity batch (pcl_terrain_batch_sources).
set_source_files_properties(src/height_field.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
