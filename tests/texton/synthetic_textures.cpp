#include "synthetic_textures.h"

#include <pcl_terrain/texton/preprocess.h>

#include <cmath>
#include <random>

namespace pcl_terrain::texton::test {
namespace {

// Gain, offset and sensor noise differ per image, as exposure does between photos.
void perturb(GrayImage& img, std::mt19937& rng) {
  std::uniform_real_distribution<double> gain(0.6, 1.0), offset(-0.1, 0.1);
  std::normal_distribution<double> n(0.0, 0.03);
  const double g = gain(rng), o = offset(rng);
  for (auto& v : img.data) v = static_cast<float>(0.5 + g * (v - 0.5) + o + n(rng));
}

}  // namespace

GrayImage stripes(int size, double theta, double period, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> phase(0.0, 2.0 * M_PI);
  const double ph = phase(rng), c = std::cos(theta), s = std::sin(theta);
  GrayImage img(size, size);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x)
      img.at(x, y) =
          static_cast<float>(0.5 + 0.4 * std::sin(2.0 * M_PI * (c * x + s * y) / period + ph));
  perturb(img, rng);
  return img;
}

GrayImage blobs(int size, double radius, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> pos(0.0, size);
  GrayImage img(size, size, 0.2f);
  const int count = static_cast<int>(0.25 * size * size / (M_PI * radius * radius * 4.0)) + 1;
  for (int b = 0; b < count * 4; ++b) {
    const double cx = pos(rng), cy = pos(rng);
    for (int y = 0; y < size; ++y)
      for (int x = 0; x < size; ++x) {
        const double r2 = (x - cx) * (x - cx) + (y - cy) * (y - cy);
        if (r2 < 9.0 * radius * radius)
          img.at(x, y) += static_cast<float>(0.6 * std::exp(-r2 / (2 * radius * radius)));
      }
  }
  perturb(img, rng);
  return img;
}

GrayImage uniformNoise(int width, int height, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  GrayImage img(width, height);
  for (auto& v : img.data) v = u(rng);
  return img;
}

GrayImage noise(int size, double sigma, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  GrayImage img(size, size);
  for (auto& v : img.data) v = static_cast<float>(n(rng));
  img = normaliseContrast(gaussianBlur(img, sigma));
  for (auto& v : img.data) v = 0.5f + 0.15f * v;
  perturb(img, rng);
  return img;
}

std::vector<TextureClass> textureClasses() {
  return {
      {"stripes0_p6", [](int s, std::uint32_t seed) { return stripes(s, 0.0, 6.0, seed); }},
      {"stripes60_p6", [](int s, std::uint32_t seed) { return stripes(s, M_PI / 3, 6.0, seed); }},
      {"stripes0_p12", [](int s, std::uint32_t seed) { return stripes(s, 0.0, 12.0, seed); }},
      {"stripes90_p4", [](int s, std::uint32_t seed) { return stripes(s, M_PI / 2, 4.0, seed); }},
      {"blobs_r2", [](int s, std::uint32_t seed) { return blobs(s, 2.0, seed); }},
      {"blobs_r5", [](int s, std::uint32_t seed) { return blobs(s, 5.0, seed); }},
      {"noise_white", [](int s, std::uint32_t seed) { return noise(s, 0.0, seed); }},
      {"noise_lowpass", [](int s, std::uint32_t seed) { return noise(s, 2.0, seed); }},
  };
}

ColourImage tint(const GrayImage& gray, const float rgb[3]) {
  ColourImage out(gray.width, gray.height);
  for (int c = 0; c < 3; ++c)
    for (std::size_t i = 0; i < gray.size(); ++i) out.rgb[c].data[i] = gray.data[i] * rgb[c];
  return out;
}

GrayImage rotate90(const GrayImage& in) {
  GrayImage out(in.height, in.width);
  for (int y = 0; y < in.height; ++y)
    for (int x = 0; x < in.width; ++x) out.at(y, in.width - 1 - x) = in.at(x, y);
  return out;
}

}  // namespace pcl_terrain::texton::test
