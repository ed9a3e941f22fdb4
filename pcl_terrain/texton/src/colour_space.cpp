#include <pcl_terrain/texton/colour_space.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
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

// The same two functions for convertColour's fast path, kBlock values at a time in loops that
// the compiler vectorises: std::pow and std::cbrt per pixel were about 25 ms of the default
// preset's 60 ms for a 500x500 photo. Each root starts from a float bit-pattern estimate (error
// below 10 %) and takes Newton steps for the inverse root in double (no division), the last
// ones below double rounding, so the results differ from std::pow / std::cbrt by a few double
// ulps (about 1e-15 relative). The planes are then rounded to float, which hides that except for
// a value within about 1e-15 of a float rounding boundary (none in the tests' fixed-seed values).
// Inputs outside the ranges below (never for photos in [0, 1]) use the std functions.
constexpr int kBlock = 64;

// Float bits of v as a float, and the float with bits i.
inline float bitsAsFloat(std::int32_t i) {
  float f;
  std::memcpy(&f, &i, sizeof f);
  return f;
}
inline std::int32_t floatBits(float f) {
  std::int32_t i;
  std::memcpy(&i, &f, sizeof i);
  return i;
}

// out[i] = linear(c[i]). Conditions use & (no short circuit) and both sides of every select are
// computed, so that the loops have no control flow and vectorise.
void linearBlock(const double* c, double* out, int count) {
  double a[kBlock], w[kBlock];
  bool fast[kBlock];
  for (int i = 0; i < count; ++i) {
    const double u = (c[i] + 0.055) / 1.055;
    const double a_i = u * u;
    fast[i] = (a_i > 1e-20) & (a_i < 1e20);
    a[i] = fast[i] ? a_i : 1.0;
    // a^(-1/5) from the bits: bits(w) = 1.2 * 2^23 (127 - 0.045) - bits(a) / 5.
    const float e = static_cast<float>(floatBits(static_cast<float>(a[i]))) * 0.2f;
    w[i] = bitsAsFloat(0x4c2c47e6 - static_cast<std::int32_t>(e));
  }
  for (int it = 0; it < 6; ++it)
    for (int i = 0; i < count; ++i) {
      const double w2 = w[i] * w[i], w5 = w2 * w2 * w[i];
      w[i] = w[i] + w[i] * (1.0 - a[i] * w5) * 0.2;
    }
  for (int i = 0; i < count; ++i) {
    const double w2 = w[i] * w[i];
    const double power = a[i] * a[i] * (w2 * w2);  // u^2.4 = a^2 a^(-4/5)
    const double low = c[i] / 12.92;
    out[i] = c[i] <= 0.04045 ? low : power;
  }
  for (int i = 0; i < count; ++i)
    if (!(c[i] <= 0.04045) && !fast[i]) out[i] = linear(c[i]);
}

// out[i] = labF(t[i]), written as linearBlock.
void labFBlock(const double* t, double* out, int count) {
  double r[kBlock], ts[kBlock];
  for (int i = 0; i < count; ++i) {
    ts[i] = (t[i] > 1e-30) & (t[i] < 1e30) ? t[i] : 1.0;
    // t^(-1/3) from the bits: bits(r) = (4/3) 2^23 (127 - 0.045) - bits(t) / 3.
    const float e = static_cast<float>(floatBits(static_cast<float>(ts[i]))) * (1.0f / 3.0f);
    r[i] = bitsAsFloat(0x54a2fa8e - static_cast<std::int32_t>(e));
  }
  for (int it = 0; it < 5; ++it)
    for (int i = 0; i < count; ++i) {
      const double r3 = r[i] * r[i] * r[i];
      r[i] = r[i] + r[i] * (1.0 - ts[i] * r3) * (1.0 / 3.0);
    }
  constexpr double d = 6.0 / 29.0;
  for (int i = 0; i < count; ++i) {
    const double root = t[i] * (r[i] * r[i]);  // t^(1/3) = t t^(-2/3)
    const double low = t[i] / (3.0 * d * d) + 4.0 / 29.0;
    out[i] = t[i] > d * d * d ? root : low;
  }
  for (int i = 0; i < count; ++i)
    if (t[i] > d * d * d && !(t[i] < 1e30)) out[i] = labF(t[i]);
}

// The Lab planes of pixels [i0, i0 + count) by the block functions.
void labBlock(const ColourImage& image, std::size_t i0, int count, std::vector<GrayImage>& out) {
  double rgb[3][kBlock], lin[3][kBlock], xyz[3][kBlock], f[3][kBlock];
  for (int c = 0; c < 3; ++c) {
    for (int i = 0; i < count; ++i) rgb[c][i] = image.rgb[c].data[i0 + i];
    linearBlock(rgb[c], lin[c], count);
  }
  for (int i = 0; i < count; ++i) {
    const double lr = lin[0][i], lg = lin[1][i], lb = lin[2][i];
    xyz[0][i] = (0.4124564 * lr + 0.3575761 * lg + 0.1804375 * lb) / 0.95047;
    xyz[1][i] = 0.2126729 * lr + 0.7151522 * lg + 0.0721750 * lb;
    xyz[2][i] = (0.0193339 * lr + 0.1191920 * lg + 0.9503041 * lb) / 1.08883;
  }
  for (int c = 0; c < 3; ++c) labFBlock(xyz[c], f[c], count);
  for (int i = 0; i < count; ++i) {
    const double fx = f[0][i], fy = f[1][i], fz = f[2][i];
    out[0].data[i0 + i] = static_cast<float>((116.0 * fy - 16.0) / 100.0);
    out[1].data[i0 + i] = static_cast<float>(500.0 * (fx - fy) / 100.0);
    out[2].data[i0 + i] = static_cast<float>(200.0 * (fy - fz) / 100.0);
  }
}

template <double (*Linear)(double), double (*F)(double)>
std::vector<GrayImage> convertColourWith(const ColourImage& image, ColourSpace space) {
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
    const double lr = Linear(R), lg = Linear(G), lb = Linear(B);
    // sRGB primaries to XYZ, divided by the D65 white point (0.95047, 1, 1.08883).
    const double X = (0.4124564 * lr + 0.3575761 * lg + 0.1804375 * lb) / 0.95047;
    const double Y = 0.2126729 * lr + 0.7151522 * lg + 0.0721750 * lb;
    const double Z = (0.0193339 * lr + 0.1191920 * lg + 0.9503041 * lb) / 1.08883;
    const double fx = F(X), fy = F(Y), fz = F(Z);
    out[0].data[i] = static_cast<float>((116.0 * fy - 16.0) / 100.0);
    out[1].data[i] = static_cast<float>(500.0 * (fx - fy) / 100.0);
    out[2].data[i] = static_cast<float>(200.0 * (fy - fz) / 100.0);
  }
  return out;
}

}  // namespace

GrayImage toGray(const ColourImage& image) {
  GrayImage out(image.width(), image.height());
  for (std::size_t i = 0; i < out.size(); ++i)
    out.data[i] = (image.rgb[0].data[i] + image.rgb[1].data[i] + image.rgb[2].data[i]) / 3.0f;
  return out;
}

std::vector<GrayImage> convertColour(const ColourImage& image, ColourSpace space) {
  if (space != ColourSpace::Lab) return convertColourWith<linear, labF>(image, space);
  std::vector<GrayImage> out(3, GrayImage(image.width(), image.height()));
  const std::size_t n = out[0].size();
  for (std::size_t i0 = 0; i0 < n; i0 += kBlock)
    labBlock(image, i0, static_cast<int>(std::min<std::size_t>(kBlock, n - i0)), out);
  return out;
}

std::vector<GrayImage> convertColourReference(const ColourImage& image, ColourSpace space) {
  return convertColourWith<linear, labF>(image, space);
}

}  // namespace pcl_terrain::texton
