#pragma once
/// \file texton_map.h
/// \brief Dense texton maps as colour PNGs for inspection (seed, figure 5.4).

#include <cstdint>
#include <string>
#include <vector>

namespace pcl_terrain::texton {

/// \brief A fixed, well-separated RGB colour for texton index i (golden-ratio hue walk), so the
/// same texton has the same colour in every map of one model.
void textonColour(int i, std::uint8_t rgb[3]);

/// \brief Writes labels (width * height texton indices, row 0 at the top) as an RGB PNG; index < 0
/// is black; the file is written atomically. \throws ImageError when it cannot be written.
void writeTextonMapPng(const std::string& path, const std::vector<int>& labels, int width,
                       int height);

}  // namespace pcl_terrain::texton
