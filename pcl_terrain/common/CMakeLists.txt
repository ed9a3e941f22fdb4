pcl_terrain_add_module(common
  SOURCES
    src/terrain_class.cpp
    src/cloud_io.cpp
    src/pcd_header_check.cpp
    src/npy_reader.cpp
    src/float_records_reader.cpp
    src/ply_reader.cpp
    src/atomic_write.cpp
    src/io_util.cpp
    src/input_files.cpp
    src/number_text.cpp
  PUBLIC_DEPENDS ${PCL_COMMON_LIBRARIES} ${PCL_IO_LIBRARIES} Eigen3::Eigen nlohmann_json::nlohmann_json)
target_include_directories(pcl_terrain_common SYSTEM PUBLIC ${PCL_INCLUDE_DIRS})
