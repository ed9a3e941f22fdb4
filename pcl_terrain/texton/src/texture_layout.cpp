#include <pcl_terrain/texton/texture_layout.h>

#include <algorithm>
#include <stdexcept>

namespace pcl_terrain::texton {

TextureLayoutFeature randomFeature(int textons, int box, std::mt19937& rng) {
  // Raw engine draws (modulo) rather than std::uniform_int_distribution, whose draws differ
  // between standard libraries: a pool is the same everywhere for a seed.
  const auto uniform = [&](int lo, int hi) {
    return lo + static_cast<int>(rng() % static_cast<unsigned>(hi - lo + 1));
  };
  TextureLayoutFeature f;
  f.texton = uniform(0, textons - 1);
  auto side = [&](int& a, int& b) {
    a = uniform(-box, box);
    b = uniform(-box, box);
    if (a > b) std::swap(a, b);
    ++b;  // [a, b] inclusive becomes [a, b + 1): never empty
  };
  side(f.x0, f.x1);
  side(f.y0, f.y1);
  return f;
}

TextonIntegral::TextonIntegral(const std::vector<int>& map, int w, int h, int textons)
    : w_(w),
      h_(h),
      textons_(textons),
      sums_(static_cast<std::size_t>(textons) * (w + 1) * (h + 1), 0u) {
  if (map.size() != static_cast<std::size_t>(w) * h)
    throw std::invalid_argument("TextonIntegral: map is not w x h");
  const std::size_t plane = static_cast<std::size_t>(w + 1) * (h + 1);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const int t = map[static_cast<std::size_t>(y) * w + x];
      if (t >= 0 && t < textons)
        ++sums_[t * plane + static_cast<std::size_t>(y + 1) * (w + 1) + (x + 1)];
    }
  // Two passes per plane: running sums along rows, then down columns.
  for (int t = 0; t < textons; ++t) {
    std::uint32_t* s = sums_.data() + t * plane;
    for (int y = 1; y <= h; ++y)
      for (int x = 1; x <= w; ++x) s[y * (w + 1) + x] += s[y * (w + 1) + x - 1];
    for (int y = 1; y <= h; ++y)
      for (int x = 1; x <= w; ++x) s[y * (w + 1) + x] += s[(y - 1) * (w + 1) + x];
  }
}

std::uint32_t TextonIntegral::count(int t, int xa, int ya, int xb, int yb) const {
  xa = std::clamp(xa, 0, w_);
  xb = std::clamp(xb, 0, w_);
  ya = std::clamp(ya, 0, h_);
  yb = std::clamp(yb, 0, h_);
  if (xb <= xa || yb <= ya || t < 0 || t >= textons_) return 0;
  const std::uint32_t* s = sums_.data() + static_cast<std::size_t>(t) * (w_ + 1) * (h_ + 1);
  const int r = w_ + 1;
  return s[yb * r + xb] - s[ya * r + xb] - s[yb * r + xa] + s[ya * r + xa];
}

float TextonIntegral::value(const TextureLayoutFeature& f, int x, int y) const {
  const int xa = std::clamp(x + f.x0, 0, w_), xb = std::clamp(x + f.x1, 0, w_);
  const int ya = std::clamp(y + f.y0, 0, h_), yb = std::clamp(y + f.y1, 0, h_);
  const int area = (xb - xa) * (yb - ya);
  if (area <= 0) return 0.0f;
  return static_cast<float>(count(f.texton, xa, ya, xb, yb)) / static_cast<float>(area);
}

}  // namespace pcl_terrain::texton
