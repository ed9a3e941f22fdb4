# Texton terrain classifier (seed 002, chapters 5 and 6).
# No VTK: images are read with libpng and libjpeg directly, from one read of the file
# (src/image_decode.h says why not through VTK's readers), and maps are written with libpng
# (VTK's PNG writer loaded 15 VTK libraries into every pcl_terrain_texton run, issue 28).
find_package(ZLIB REQUIRED)  # PNG validation before decoding (see src/image_check.h)
find_package(PNG REQUIRED)
find_package(JPEG REQUIRED)

pcl_terrain_add_module(texton
  SOURCES
    src/image_io.cpp
    src/png_check.cpp
    src/jpeg_check.cpp
    src/png_decode.cpp
    src/jpeg_decode.cpp
    src/cloud_to_gray.cpp
    src/colour_space.cpp
    src/preprocess.cpp
    src/filter_kernel.cpp
    src/filter_bank.cpp
    src/convolution.cpp
    src/fft_correlation.cpp
    src/spectral_pairs.cpp
    src/texton_kernel.cpp
    src/batch_fft.cpp
    src/batch_fft_portable.cpp
    src/batch_fft_avx2.cpp
    src/nearest_portable.cpp
    src/nearest_avx2.cpp
    src/convolution_portable.cpp
    src/convolution_avx2.cpp
    src/kmeans.cpp
    src/texton_dictionary.cpp
    src/texton_histogram.cpp
    src/histogram_distance.cpp
    src/view_fusion.cpp
    src/texton_settings.cpp
    src/kernel_map.cpp
    src/linear_svm.cpp
    src/feature_classifier.cpp
    src/vlad.cpp
    src/texton_features.cpp
    src/textonboost_settings.cpp
    src/winn_bank.cpp
    src/texture_layout.cpp
    src/joint_boost.cpp
    src/textonboost.cpp
    src/textonboost_io.cpp
    src/texton_classifier.cpp
    src/model_io.cpp
    src/texton_map.cpp
    src/lbp.cpp
    src/confusion_matrix.cpp
    src/dataset.cpp
  PUBLIC_DEPENDS pcl_terrain::common
  PRIVATE_DEPENDS FLANN::FLANN ZLIB::ZLIB PNG::PNG JPEG::JPEG
  PKGCONFIG_REQUIRES pcl_terrain_common)
# The AVX2 kernels are compiled for AVX2 and FMA in their own files and called only after a run-time CPU
# check (texton_kernel.cpp); everything else stays at the baseline ISA (no -march flags).
set_source_files_properties(src/batch_fft_avx2.cpp src/nearest_avx2.cpp src/convolution_avx2.cpp
  PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma")
# colour_space.cpp: without trapping math GCC may if-convert the Lab loops' selects (whose sides
# both are computed) and vectorise them; no value changes (the flag only drops FP-trap semantics).
set_source_files_properties(src/colour_space.cpp PROPERTIES COMPILE_OPTIONS "-fno-trapping-math")
# File-local names that clash with another file's in a unity batch (pcl_terrain_batch_sources).
set_source_files_properties(src/png_decode.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
