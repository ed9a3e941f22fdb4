pcl_terrain_add_test(test_hough
  SOURCES test_plane_hough_space.cpp test_vote_kernels.cpp
  DEPENDS pcl_terrain::hough
  LABELS hough)
