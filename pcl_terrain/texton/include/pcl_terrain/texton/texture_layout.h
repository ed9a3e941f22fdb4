#pragma once
/// \file texture_layout.h
/// \brief TextonBoost's texture-layout features: the share of one texton inside a rectangle placed
/// relative to the pixel, from per-texton integral images (Shotton et al., IJCV 2009, section 4.1).

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

namespace pcl_terrain::texton {

/// \brief Texton `texton` in the rectangle [x0, x1) x [y0, y1) [px] relative to the pixel.
struct TextureLayoutFeature {
  int texton = 0;  ///< \brief texton index
  int x0 = 0;      ///< \brief left edge, relative to the pixel [px]
  int y0 = 0;      ///< \brief top edge, relative to the pixel [px]
  int x1 = 1;      ///< \brief right edge (exclusive) [px], > x0
  int y1 = 1;      ///< \brief bottom edge (exclusive) [px], > y0
};

/// \brief A random feature: uniform texton, corners uniform in [-box, box] [px], each side at least
/// 1 px.
TextureLayoutFeature randomFeature(int textons, int box, std::mt19937& rng);

/// \brief Per-texton integral images of a texton map: counts of every texton in any rectangle in
/// four lookups. (w + 1) (h + 1) counts per texton.
class TextonIntegral {
 public:
  /// \brief Builds the images of a w x h map of texton indices in [0, textons).
  TextonIntegral(const std::vector<int>& map, int w, int h, int textons);
  /// \brief Share in [0, 1] of texton f.texton among the pixels of f's rectangle placed at pixel
  /// (x, y), clipped to the image (the clipped area is the denominator); 0 when nothing is left.
  float value(const TextureLayoutFeature& f, int x, int y) const;
  /// \brief Count of texton t in [xa, xb) x [ya, yb), clipped to the image.
  std::uint32_t count(int t, int xa, int ya, int xb, int yb) const;

 private:
  int w_ = 0, h_ = 0, textons_ = 0;
  std::vector<std::uint32_t> sums_;  // [texton][(y) (w + 1) + x]
};

/// \brief Quantises a share v in [0, 1] into levels steps of sqrt(v): finer near 0, where the
/// shares of most textons lie.
inline int quantiseShare(float v, int levels) {
  const int q = static_cast<int>(levels * std::sqrt(std::max(0.0f, v)));
  return q < levels ? q : levels - 1;
}

}  // namespace pcl_terrain::texton
