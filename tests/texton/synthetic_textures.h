#pragma once
// Synthetic grayscale textures for the texton tests: oriented stripes at several frequencies,
// blobs of several sizes and noise with different spectra. Deterministic for a seed; every image
// gets its own random phase, gain and additive noise so that no two samples are identical.
#include <pcl_terrain/texton/colour_image.h>

#include <cstdint>
#include <string>
#include <vector>

namespace pcl_terrain::texton::test {

/// Sinusoidal stripes: theta [rad] is the direction across the stripes, period [px].
GrayImage stripes(int size, double theta, double period, std::uint32_t seed);
/// Random Gaussian blobs of the given radius [px] on a dark background.
GrayImage blobs(int size, double radius, std::uint32_t seed);
/// Every pixel drawn uniformly from [0, 1), no other structure: width x height [px].
GrayImage uniformNoise(int width, int height, std::uint32_t seed);
/// White noise low-pass filtered by a Gaussian of sigma [px] (0: white).
GrayImage noise(int size, double sigma, std::uint32_t seed);

/// One texture class: a name and a generator.
struct TextureClass {
  std::string name;
  GrayImage (*make)(int size, std::uint32_t seed);
};
/// Eight classes: stripes 0/60 deg period 6, stripes 0 deg period 12, stripes 90 deg period 4,
/// blobs radius 2 and 5, white noise, low-pass noise (sigma 2).
std::vector<TextureClass> textureClasses();

/// A gray texture tinted: each plane is gray * rgb[c] (a surface of that colour, shaded by the
/// texture).
ColourImage tint(const GrayImage& gray, const float rgb[3]);

/// Rotates by 90 degrees counter-clockwise.
GrayImage rotate90(const GrayImage& in);

}  // namespace pcl_terrain::texton::test
