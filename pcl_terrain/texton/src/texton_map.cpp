#include <pcl_terrain/texton/texton_map.h>

#include <pcl_terrain/texton/image_io.h>

#include <cmath>

namespace pcl_terrain::texton {

void textonColour(int i, std::uint8_t rgb[3]) {
  if (i < 0) {
    rgb[0] = rgb[1] = rgb[2] = 0;
    return;
  }
  const double h = std::fmod(i * 0.618033988749895, 1.0) * 6.0;
  const double v = (i % 3 == 0) ? 1.0 : (i % 3 == 1 ? 0.8 : 0.6), s = 0.85;  // vary value too
  const double c = v * s, x = c * (1.0 - std::fabs(std::fmod(h, 2.0) - 1.0)), m = v - c;
  double r = 0, g = 0, b = 0;
  switch (static_cast<int>(h)) {
    case 0:
      r = c;
      g = x;
      break;
    case 1:
      r = x;
      g = c;
      break;
    case 2:
      g = c;
      b = x;
      break;
    case 3:
      g = x;
      b = c;
      break;
    case 4:
      r = x;
      b = c;
      break;
    default:
      r = c;
      b = x;
      break;
  }
  rgb[0] = static_cast<std::uint8_t>(std::lround((r + m) * 255));
  rgb[1] = static_cast<std::uint8_t>(std::lround((g + m) * 255));
  rgb[2] = static_cast<std::uint8_t>(std::lround((b + m) * 255));
}

void writeTextonMapPng(const std::string& path, const std::vector<int>& labels, int width,
                       int height) {
  if (labels.size() != static_cast<std::size_t>(width) * height)
    throw ImageError(path, "texton map size mismatch");
  std::vector<std::uint8_t> rgb(labels.size() * 3);
  for (std::size_t p = 0; p < labels.size(); ++p) textonColour(labels[p], &rgb[p * 3]);
  writeRgbPng(path, width, height, rgb);
}

}  // namespace pcl_terrain::texton
