cmake_minimum_required(VERSION 3.16)
project(terrain_app LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(pcl_terrain REQUIRED COMPONENTS hough)
add_executable(ground_in_a_pipeline ground_in_a_pipeline.cpp)
# PCL's reader is the program's own choice: pcl_terrain does not link pcl_io.
target_link_libraries(ground_in_a_pipeline PRIVATE pcl_terrain::hough ${PCL_IO_LIBRARIES})
add_executable(ransac_swap ransac_swap.cpp)
target_link_libraries(ransac_swap PRIVATE pcl_terrain::hough ${PCL_IO_LIBRARIES})
