#pragma once
/// \file colour_image.h
/// \brief An RGB image as three float planes, and its gray (mean of R, G, B) as the seed uses it.

#include <pcl_terrain/texton/gray_image.h>

#include <array>

namespace pcl_terrain::texton {

/// \brief RGB image as three planes of equal size, intensities in [0, 1] when read from 8-bit
/// files. Planar because every step after loading (downsampling, filtering, cropping) works on one
/// plane.
struct ColourImage {
  std::array<GrayImage, 3> rgb;  ///< \brief red, green and blue planes, each width x height [px]

  ColourImage() = default;
  /// \brief Black image of w x h pixels [px].
  ColourImage(int w, int h) : rgb{GrayImage(w, h), GrayImage(w, h), GrayImage(w, h)} {}
  /// \brief A gray image as three equal planes. Implicit on purpose: every API that takes colour
  /// photos also takes gray ones (R = G = B), as they were taken before colour existed.
  ColourImage(const GrayImage& gray)
      : rgb{gray, gray, gray} {}  // NOLINT(google-explicit-constructor)

  /// \brief Columns [px].
  int width() const { return rgb[0].width; }
  /// \brief Rows [px].
  int height() const { return rgb[0].height; }
  /// \brief True when the image holds no pixel.
  bool empty() const { return rgb[0].empty(); }
};

/// \brief Mean of R, G and B per pixel (the seed's gray, section 5.1).
GrayImage toGray(const ColourImage& image);

}  // namespace pcl_terrain::texton
