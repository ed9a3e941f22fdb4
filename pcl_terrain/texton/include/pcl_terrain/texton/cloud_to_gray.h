#pragma once
/// \file cloud_to_gray.h
/// \brief Organised colour or intensity clouds to grayscale, so an RGB-D or stereo frame
/// classifies the same way as a photo.

#include <pcl_terrain/texton/gray_image.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

namespace pcl_terrain::texton {

/// \brief Mean of R, G, B in [0, 1] per pixel of an organised cloud; the cloud's (col, row) is
/// the image's (x, y). Points with non-finite xyz keep their colour (colour is valid even where
/// depth is not). Returns an empty image for an unorganised cloud (height == 1).
GrayImage cloudToGray(const pcl::PointCloud<pcl::PointXYZRGB>& cloud);

/// \brief Intensity per pixel of an organised cloud, rescaled linearly so that the cloud's
/// finite minimum maps to 0 and its maximum to 1 (intensity units differ per sensor).
/// Non-finite intensities become 0. Returns an empty image for an unorganised cloud.
GrayImage cloudToGray(const pcl::PointCloud<pcl::PointXYZI>& cloud);

}  // namespace pcl_terrain::texton
