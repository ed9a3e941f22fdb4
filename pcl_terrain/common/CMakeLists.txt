pcl_terrain_add_module(common
  SOURCES src/terrain_class.cpp
  PUBLIC_DEPENDS ${PCL_COMMON_LIBRARIES} ${PCL_IO_LIBRARIES} Eigen3::Eigen nlohmann_json::nlohmann_json)
target_include_directories(pcl_terrain_common SYSTEM PUBLIC ${PCL_INCLUDE_DIRS})
