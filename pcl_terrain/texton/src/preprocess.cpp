#include <pcl_terrain/texton/preprocess.h>

#include "mirror_index.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pcl_terrain::texton {
namespace {

using detail::reflect;

std::vector<float> gaussianTaps(double sigma) {
  const int r = std::max(1, static_cast<int>(std::ceil(3.0 * sigma)));
  std::vector<float> taps(2 * r + 1);
  double sum = 0.0;
  for (int i = -r; i <= r; ++i)
    sum += taps[i + r] = static_cast<float>(std::exp(-0.5 * i * i / (sigma * sigma)));
  for (auto& t : taps) t = static_cast<float>(t / sum);
  return taps;
}

}  // namespace

GrayImage gaussianBlur(const GrayImage& image, double sigma) {
  if (sigma <= 0.0 || image.empty()) return image;
  const std::vector<float> taps = gaussianTaps(sigma);
  const int r = static_cast<int>(taps.size() / 2);
  const int w = image.width, h = image.height;
  // Mirrored source index of every tap position, once per axis, so the loops below do no
  // border arithmetic (the same sums in the same order as reflecting per tap).
  std::vector<int> rx(w + 2 * r), ry(h + 2 * r);
  for (int i = -r; i < w + r; ++i) rx[i + r] = reflect(i, w);
  for (int i = -r; i < h + r; ++i) ry[i + r] = reflect(i, h);
  GrayImage tmp(w, h), out(w, h);
  // Horizontal pass on a mirrored copy of the row, tap by tap over the whole row: each output
  // is still 0 + t_0 s_0 + t_1 s_1 + ... in tap order (the same float sums as one pixel at a time,
  // bit for bit), but the inner loop is contiguous and vectorises (it was an indexed gather per
  // tap: most of the default preset's colour blur time).
  std::vector<float> row(w + 2 * r);
  for (int y = 0; y < h; ++y) {
    const float* src = image.data.data() + static_cast<std::size_t>(y) * w;
    float* dst = tmp.data.data() + static_cast<std::size_t>(y) * w;
    for (int i = 0; i < w + 2 * r; ++i) row[i] = src[rx[i]];
    std::fill(dst, dst + w, 0.0f);
    for (int k = 0; k <= 2 * r; ++k) {
      const float t = taps[k];
      const float* in = row.data() + k;
      for (int x = 0; x < w; ++x) dst[x] += t * in[x];
    }
  }
  // Vertical pass row by row: the inner loop over x is contiguous and vectorises.
  for (int y = 0; y < h; ++y) {
    float* dst = out.data.data() + static_cast<std::size_t>(y) * w;
    for (int k = 0; k <= 2 * r; ++k) {
      const float* src = tmp.data.data() + static_cast<std::size_t>(ry[y + k]) * w;
      const float t = taps[k];
      if (k == 0)
        for (int x = 0; x < w; ++x) dst[x] = t * src[x];
      else
        for (int x = 0; x < w; ++x) dst[x] += t * src[x];
    }
  }
  return out;
}

GrayImage downsample(const GrayImage& image, double factor) {
  if (!(factor >= 1.0)) throw std::invalid_argument("downsample factor must be >= 1");
  if (factor == 1.0 || image.empty()) return image;
  const GrayImage blurred = gaussianBlur(image, (factor - 1.0) / 2.0);
  const int w = std::max(1, static_cast<int>(std::lround(image.width / factor)));
  const int h = std::max(1, static_cast<int>(std::lround(image.height / factor)));
  const double sx = static_cast<double>(image.width) / w,
               sy = static_cast<double>(image.height) / h;
  GrayImage out(w, h);
  for (int y = 0; y < h; ++y) {
    const double fy = std::clamp((y + 0.5) * sy - 0.5, 0.0, image.height - 1.0);
    const int y0 = static_cast<int>(fy), y1 = std::min(y0 + 1, image.height - 1);
    const float ay = static_cast<float>(fy - y0);
    for (int x = 0; x < w; ++x) {
      const double fx = std::clamp((x + 0.5) * sx - 0.5, 0.0, image.width - 1.0);
      const int x0 = static_cast<int>(fx), x1 = std::min(x0 + 1, image.width - 1);
      const float ax = static_cast<float>(fx - x0);
      const float top = (1 - ax) * blurred.at(x0, y0) + ax * blurred.at(x1, y0);
      const float bot = (1 - ax) * blurred.at(x0, y1) + ax * blurred.at(x1, y1);
      out.at(x, y) = (1 - ay) * top + ay * bot;
    }
  }
  return out;
}

GrayImage normaliseContrast(const GrayImage& image) {
  GrayImage out = image;
  if (image.empty()) return out;
  double mean = 0.0, sq = 0.0;
  for (float v : image.data) mean += v;
  mean /= image.size();
  for (float v : image.data) sq += (v - mean) * (v - mean);
  const double sd = std::sqrt(sq / image.size());
  for (auto& v : out.data) v = sd > 1e-12 ? static_cast<float>((v - mean) / sd) : 0.0f;
  return out;
}

GrayImage crop(const GrayImage& image, int x0, int y0, int w, int h) {
  const int xa = std::clamp(x0, 0, image.width), ya = std::clamp(y0, 0, image.height);
  const int xb = std::clamp(x0 + w, 0, image.width), yb = std::clamp(y0 + h, 0, image.height);
  GrayImage out(xb - xa, yb - ya);
  for (int y = ya; y < yb; ++y)
    for (int x = xa; x < xb; ++x) out.at(x - xa, y - ya) = image.at(x, y);
  return out;
}

ResponseImage cropResponses(const ResponseImage& r, int x0, int y0, int w, int h) {
  const int xa = std::clamp(x0, 0, r.width), ya = std::clamp(y0, 0, r.height);
  const int xb = std::clamp(x0 + w, 0, r.width), yb = std::clamp(y0 + h, 0, r.height);
  ResponseImage out;
  out.width = xb - xa;
  out.height = yb - ya;
  out.dims = r.dims;
  out.data.reserve(out.pixels() * r.dims);
  for (int y = ya; y < yb; ++y) {
    const float* row = r.data.data() + (static_cast<std::size_t>(y) * r.width + xa) * r.dims;
    out.data.insert(out.data.end(), row, row + static_cast<std::size_t>(out.width) * r.dims);
  }
  return out;
}

std::vector<GrayImage> tiles(const GrayImage& image, int tile) {
  std::vector<GrayImage> out;
  if (tile <= 0) return out;
  for (int y = 0; y + tile <= image.height; y += tile)
    for (int x = 0; x + tile <= image.width; x += tile)
      out.push_back(crop(image, x, y, tile, tile));
  return out;
}

}  // namespace pcl_terrain::texton
