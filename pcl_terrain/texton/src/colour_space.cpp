#include <pcl_terrain/texton/colour_space.h>

#include <cmath>
#include <stdexcept>

namespace pcl_terrain::texton {
namespace {

// sRGB gamma expansion (IEC 61966-2-1).
double linear(double c) {
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

// CIE f(t) of the L*a*b* definition.
double labF(double t) {
  constexpr double d = 6.0 / 29.0;
  return t > d * d * d ? std::cbrt(t) : t / (3.0 * d * d) + 4.0 / 29.0;
}

}  // namespace

GrayImage toGray(const ColourImage& image) {
  GrayImage out(image.width(), image.height());
  for (std::size_t i = 0; i < out.size(); ++i)
    out.data[i] = (image.rgb[0].data[i] + image.rgb[1].data[i] + image.rgb[2].data[i]) / 3.0f;
  return out;
}

std::vector<GrayImage> convertColour(const ColourImage& image, ColourSpace space) {
  if (space == ColourSpace::Gray) return {toGray(image)};
  const int w = image.width(), h = image.height();
  std::vector<GrayImage> out(3, GrayImage(w, h));
  const auto& [r, g, b] = image.rgb;
  for (std::size_t i = 0; i < out[0].size(); ++i) {
    const double R = r.data[i], G = g.data[i], B = b.data[i];
    if (space == ColourSpace::Opponent) {
      out[0].data[i] = static_cast<float>((R + G + B) / 3.0);
      out[1].data[i] = static_cast<float>((R - G) / 2.0);
      out[2].data[i] = static_cast<float>((R + G - 2.0 * B) / 4.0);
      continue;
    }
    const double lr = linear(R), lg = linear(G), lb = linear(B);
    // sRGB primaries to XYZ, divided by the D65 white point (0.95047, 1, 1.08883).
    const double X = (0.4124564 * lr + 0.3575761 * lg + 0.1804375 * lb) / 0.95047;
    const double Y = 0.2126729 * lr + 0.7151522 * lg + 0.0721750 * lb;
    const double Z = (0.0193339 * lr + 0.1191920 * lg + 0.9503041 * lb) / 1.08883;
    const double fx = labF(X), fy = labF(Y), fz = labF(Z);
    out[0].data[i] = static_cast<float>((116.0 * fy - 16.0) / 100.0);
    out[1].data[i] = static_cast<float>(500.0 * (fx - fy) / 100.0);
    out[2].data[i] = static_cast<float>(200.0 * (fy - fz) / 100.0);
  }
  return out;
}

}  // namespace pcl_terrain::texton
