find_package(VTK REQUIRED COMPONENTS IOImage CommonCore CommonDataModel)
pcl_terrain_add_test(test_texton
  SOURCES
    synthetic_textures.cpp
    test_filter_bank.cpp
    test_convolution.cpp
    test_fast_paths.cpp
    test_batch_fft.cpp
    test_kmeans.cpp
    test_texton_histogram.cpp
    test_histogram_distance.cpp
    test_view_fusion.cpp
    test_image_io.cpp
    test_image_check.cpp
    test_image_decode.cpp
    test_texton_classifier.cpp
    test_model_io.cpp
    test_lbp.cpp
    test_real_textures.cpp
    test_colour_space.cpp
    test_kernel_map.cpp
    test_linear_svm.cpp
    test_feature_classifier.cpp
    test_vlad.cpp
    test_texton_features.cpp
    test_colour_classifier.cpp
    test_textonboost.cpp
  DEPENDS pcl_terrain::texton FLANN::FLANN VTK::IOImage VTK::CommonCore VTK::CommonDataModel
  LABELS texton)
vtk_module_autoinit(TARGETS test_texton MODULES VTK::IOImage VTK::CommonCore VTK::CommonDataModel)

# The command-line tool, run as a user would: exit codes, JSON lines, named errors.
if(TARGET pcl_terrain_texton_tool)
  pcl_terrain_add_test(test_texton_tool
    SOURCES test_texton_tool.cpp synthetic_textures.cpp
    DEPENDS pcl_terrain::texton
    LABELS texton)
  target_compile_definitions(test_texton_tool PRIVATE TEXTON_TOOL="$<TARGET_FILE:pcl_terrain_texton_tool>")
  add_dependencies(test_texton_tool pcl_terrain_texton_tool)
endif()
