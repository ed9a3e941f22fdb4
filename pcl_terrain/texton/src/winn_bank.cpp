#include <pcl_terrain/texton/winn_bank.h>

#include <pcl_terrain/texton/colour_space.h>
#include <pcl_terrain/texton/preprocess.h>

#include <algorithm>

namespace pcl_terrain::texton {
namespace {

// Central differences with the border pixel repeated: d/dx (dx = 1, 0) or d/dy (0, 1).
float derivative(const GrayImage& g, int x, int y, int dx, int dy) {
  const int xa = std::clamp(x - dx, 0, g.width - 1), xb = std::clamp(x + dx, 0, g.width - 1);
  const int ya = std::clamp(y - dy, 0, g.height - 1), yb = std::clamp(y + dy, 0, g.height - 1);
  return 0.5f * (g.at(xb, yb) - g.at(xa, ya));
}

// Five-point Laplacian, border pixel repeated.
float laplacian(const GrayImage& g, int x, int y) {
  return g.at(std::min(x + 1, g.width - 1), y) + g.at(std::max(x - 1, 0), y) +
         g.at(x, std::min(y + 1, g.height - 1)) + g.at(x, std::max(y - 1, 0)) - 4.0f * g.at(x, y);
}

}  // namespace

ResponseImage winnResponses(const ColourImage& photo) {
  const std::vector<GrayImage> lab = convertColour(photo, ColourSpace::Lab);
  const int w = photo.width(), h = photo.height();
  ResponseImage r;
  r.width = w;
  r.height = h;
  r.dims = kWinnDims;
  r.data.assign(r.pixels() * kWinnDims, 0.0f);
  auto put = [&](int d, const auto& f) {
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        r.data[(static_cast<std::size_t>(y) * w + x) * kWinnDims + d] = f(x, y);
  };
  int d = 0;
  for (double s : {1.0, 2.0, 4.0})
    for (int c = 0; c < 3; ++c) {
      const GrayImage g = gaussianBlur(lab[c], s);
      put(d++, [&](int x, int y) { return g.at(x, y); });
    }
  for (double s : {2.0, 4.0}) {
    const GrayImage g = gaussianBlur(lab[0], s);
    const float k = static_cast<float>(s);
    put(d++, [&](int x, int y) { return k * derivative(g, x, y, 1, 0); });
    put(d++, [&](int x, int y) { return k * derivative(g, x, y, 0, 1); });
  }
  for (double s : {1.0, 2.0, 4.0, 8.0}) {
    const GrayImage g = gaussianBlur(lab[0], s);
    const float k = static_cast<float>(s * s);
    put(d++, [&](int x, int y) { return k * laplacian(g, x, y); });
  }
  return r;
}

}  // namespace pcl_terrain::texton
