#pragma once
/// \file colour_space.h
/// \brief RGB to the colour spaces the texton features use: an intensity plane for the filter
/// bank and two chroma planes for the colour features.

#include <pcl_terrain/common/enum_names.h>
#include <pcl_terrain/texton/colour_image.h>

#include <string>
#include <vector>

namespace pcl_terrain::texton {

/// \brief Which planes a photo becomes.
enum class ColourSpace {
  Gray,      ///< one plane: (R + G + B) / 3, the seed's
  Opponent,  ///< intensity (R + G + B) / 3, red-green (R - G) / 2, yellow-blue (R + G - 2 B) / 4
  Lab        ///< CIE L*a*b* (sRGB, D65) divided by 100: L in [0, 1], a and b about [-1, 1]
};

/// \brief The colour space names of --colour and model files.
constexpr auto enumNameTable(ColourSpace) {
  return makeEnumNames<ColourSpace>("colour space", "?", {"gray", "opponent", "lab"});
}

/// \brief The planes of image in the given space: intensity first, then the chroma planes
/// (1 plane for Gray, 3 otherwise). All planes are in units of about [0, 1] (chroma about
/// [-1, 1]) so that one chroma weight means the same in both colour spaces.
/// \note Lab: the sRGB gamma and the cube root are evaluated by a float start and two Newton
/// steps in double, not std::pow / std::cbrt (5x less time); the float planes equal
/// convertColourReference's except where a double value lies within about 1e-15 of a float
/// rounding boundary (none in the tests' 2.6 million fixed-seed values).
std::vector<GrayImage> convertColour(const ColourImage& image, ColourSpace space);

/// \brief convertColour with std::pow and std::cbrt per pixel, the definition as first written:
/// kept as the tests' reference for convertColour.
std::vector<GrayImage> convertColourReference(const ColourImage& image, ColourSpace space);

}  // namespace pcl_terrain::texton
