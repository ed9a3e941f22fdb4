cmake_minimum_required(VERSION 3.16)
# LANGUAGES CXX only: the package config enables the C that PCL's VTK needs itself (issue 26).
project(downstream LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(pcl_terrain REQUIRED COMPONENTS hough)
add_executable(downstream_classify main.cpp)
target_link_libraries(downstream_classify PRIVATE pcl_terrain::hough)
# pcl_terrain_classify --roi --labels through the library pipeline (under 40 lines).
add_executable(classify_roi_labels classify_roi_labels.cpp)
target_link_libraries(classify_roi_labels PRIVATE pcl_terrain::hough)
# The driving module when the installed package has it (the install test says so).
if(WITH_DRIVING)
  find_package(pcl_terrain REQUIRED COMPONENTS stepfield driving)
  add_executable(downstream_drive drive.cpp)
  target_link_libraries(downstream_drive PRIVATE pcl_terrain::driving)
  # pcl_terrain_map through the library's DrivingSession (under 40 lines).
  add_executable(map_drive map_drive.cpp)
  target_link_libraries(map_drive PRIVATE pcl_terrain::driving)
endif()
