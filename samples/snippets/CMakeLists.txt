cmake_minimum_required(VERSION 3.16)
# C as well as C++: PCL pulls in VTK, whose MPI target needs MPI::MPI_C; without C, generation fails.
project(terrain_app LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(pcl_terrain REQUIRED COMPONENTS hough)
add_executable(ground_in_a_pipeline ground_in_a_pipeline.cpp)
target_link_libraries(ground_in_a_pipeline PRIVATE pcl_terrain::hough)
add_executable(ransac_swap ransac_swap.cpp)
target_link_libraries(ransac_swap PRIVATE pcl_terrain::hough)
