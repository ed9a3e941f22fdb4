#pragma once
/// \file gray_image.h
/// \brief A single-channel float image, row-major, the one image type of the texton module.

#include <cstddef>
#include <vector>

namespace pcl_terrain::texton {

/// \brief Grayscale image, row-major, intensities in [0, 1] when read from 8-bit files.
struct GrayImage {
  int width = 0;            ///< \brief columns [px]
  int height = 0;           ///< \brief rows [px]
  std::vector<float> data;  ///< \brief width * height intensities, row 0 first

  GrayImage() = default;
  /// \brief Image of w x h pixels [px] filled with value.
  GrayImage(int w, int h, float value = 0.0f)
      : width(w),
        height(h),
        data(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), value) {}

  /// \brief Pixel count [px].
  std::size_t size() const { return data.size(); }
  /// \brief True when the image holds no pixel.
  bool empty() const { return data.empty(); }
  /// \brief Intensity at column x, row y (no bounds check).
  float& at(int x, int y) { return data[static_cast<std::size_t>(y) * width + x]; }
  /// \brief Intensity at column x, row y (no bounds check).
  float at(int x, int y) const { return data[static_cast<std::size_t>(y) * width + x]; }
};

/// \brief Per-pixel filter responses: pixel-major, dims values per pixel (the layout FLANN queries
/// want).
struct ResponseImage {
  int width = 0;            ///< \brief columns [px]
  int height = 0;           ///< \brief rows [px]
  int dims = 0;             ///< \brief responses per pixel
  std::vector<float> data;  ///< \brief (y * width + x) * dims + d

  /// \brief Pixel count [px].
  std::size_t pixels() const {
    return static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  }
  /// \brief Pointer to the dims responses of pixel index p.
  const float* pixel(std::size_t p) const { return data.data() + p * dims; }
};

}  // namespace pcl_terrain::texton
