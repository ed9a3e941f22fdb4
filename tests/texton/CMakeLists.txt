find_package(VTK REQUIRED COMPONENTS IOImage CommonCore CommonDataModel)
pcl_terrain_add_test(test_texton
  SOURCES
    synthetic_textures.cpp
    test_filter_bank.cpp
    test_convolution.cpp
    test_kmeans.cpp
    test_texton_histogram.cpp
    test_histogram_distance.cpp
    test_view_fusion.cpp
    test_image_io.cpp
    test_texton_classifier.cpp
    test_model_io.cpp
    test_lbp.cpp
    test_real_textures.cpp
  DEPENDS pcl_terrain::texton FLANN::FLANN VTK::IOImage VTK::CommonCore VTK::CommonDataModel
  LABELS texton)
vtk_module_autoinit(TARGETS test_texton MODULES VTK::IOImage VTK::CommonCore VTK::CommonDataModel)
