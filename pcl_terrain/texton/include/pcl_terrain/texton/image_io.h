#pragma once
/// \file image_io.h
/// \brief PNG/JPEG reading to grayscale and PNG writing through VTK's IO readers (no display
/// needed).

#include <pcl_terrain/texton/colour_image.h>

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace pcl_terrain::texton {

/// \brief An image file that cannot be used; what() names the file and the reason.
class ImageError : public std::runtime_error {
 public:
  /// \brief Error for file path with a human-readable reason.
  ImageError(const std::string& path, const std::string& reason)
      : std::runtime_error(path + ": " + reason) {}
};

/// \brief Smallest accepted image side [px]; smaller images carry no texture to classify.
constexpr int kMinImageSide = 8;

/// \brief Largest image file the loaders read [bytes] (256 MiB).
constexpr std::size_t kMaxImageFileBytes = std::size_t{256} << 20;

/// \brief Reads an 8-bit PNG or JPEG (gray, gray+alpha, RGB, RGBA) as R, G, B planes in [0, 1];
/// a gray file fills all three planes, alpha is ignored.
/// \throws ImageError for a missing, unreadable, corrupt, 16-bit or too small (< kMinImageSide)
/// file.
ColourImage loadColourImage(const std::string& path);

/// \brief Reads the same files and averages the colour channels to gray in [0, 1], as the seed
/// does (section 5.1). \throws ImageError as loadColourImage().
GrayImage loadGrayImage(const std::string& path);

/// \brief True when the file name ends in .png, .jpg or .jpeg (any case).
bool hasImageExtension(const std::string& path);

/// \brief Writes an 8-bit RGB PNG; rgb holds width * height * 3 bytes, row 0 is the top row.
/// \throws ImageError when the file cannot be written.
void writeRgbPng(const std::string& path, int width, int height,
                 const std::vector<std::uint8_t>& rgb);

}  // namespace pcl_terrain::texton
