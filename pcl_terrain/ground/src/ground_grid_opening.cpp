// Grey-level opening of a grid by a square window in O(squares) whatever its size (van Herk 1992,
// Gil & Werman 1993): step (7) of the ground segmentation opens its minimum-height grid with up to
// a few dozen windows, so a cost growing with the window would dominate the segmentation.
#include "ground_internal.h"

#include <algorithm>
#include <cstddef>

namespace pcl_terrain::detail {

namespace {

float* rowOf(float* p, int y, int w) {
  return p + static_cast<std::size_t>(y) * w;
}
const float* rowOf(const float* p, int y, int w) {
  return p + static_cast<std::size_t>(y) * w;
}

// Per column, the min (or max) over the rows y - r .. y + r, clipped at the borders. The rows are
// cut into blocks of 2r + 1: a prefix pass down each block (g), a suffix pass up it (s), and every
// window, which spans at most two blocks, is op(s[first row], g[last row]). Each pass works on
// whole rows, so that its inner loop vectorises.
template <class Op>
void slideRows(const float* in, float* out, int w, int h, int r, float* g, float* s, Op op) {
  const int k = 2 * r + 1;
  for (int y = 0; y < h; ++y) {
    const float* src = rowOf(in, y, w);
    float* dst = rowOf(g, y, w);
    if (y % k == 0) {
      std::copy(src, src + w, dst);
      continue;
    }
    const float* prev = rowOf(g, y - 1, w);
    for (int x = 0; x < w; ++x) dst[x] = op(prev[x], src[x]);
  }
  for (int y = h - 1; y >= 0; --y) {
    const float* src = rowOf(in, y, w);
    float* dst = rowOf(s, y, w);
    if (y % k == k - 1 || y == h - 1) {
      std::copy(src, src + w, dst);
      continue;
    }
    const float* next = rowOf(s, y + 1, w);
    for (int x = 0; x < w; ++x) dst[x] = op(next[x], src[x]);
  }
  for (int y = 0; y < h; ++y) {
    const int a = std::max(0, y - r), b = std::min(h - 1, y + r);
    float* dst = rowOf(out, y, w);
    if (a / k != b / k) {
      const float* sa = rowOf(s, a, w);
      const float* gb = rowOf(g, b, w);
      for (int x = 0; x < w; ++x) dst[x] = op(sa[x], gb[x]);
    } else if (a % k == 0) {  // a window clipped at the top, or exactly one block
      const float* gb = rowOf(g, b, w);
      std::copy(gb, gb + w, dst);
    } else {  // clipped at the bottom: from a to the end of the grid, which ends its block
      const float* sa = rowOf(s, a, w);
      std::copy(sa, sa + w, dst);
    }
  }
}

// h rows of w -> w rows of h, in tiles that stay in cache.
void transpose(const float* in, float* out, int w, int h) {
  constexpr int kTile = 16;
  for (int y0 = 0; y0 < h; y0 += kTile)
    for (int x0 = 0; x0 < w; x0 += kTile) {
      const int y1 = std::min(h, y0 + kTile), x1 = std::min(w, x0 + kTile);
      for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x)
          out[static_cast<std::size_t>(x) * h + y] = in[y * std::size_t(w) + x];
    }
}

}  // namespace

void openSquares(const float* in, float* out, int nx, int ny, int r, float* a, float* b, float* c,
                 float* d) {
  const auto lower = [](float p, float q) { return q < p ? q : p; };
  const auto higher = [](float p, float q) { return q > p ? q : p; };
  // A square window is separable: erode along y, then x, dilate along x, then y; the passes along
  // x run on the transposed grid, so that every pass works on contiguous rows.
  slideRows(in, a, nx, ny, r, c, d, lower);
  transpose(a, b, nx, ny);
  slideRows(b, a, ny, nx, r, c, d, lower);
  slideRows(a, b, ny, nx, r, c, d, higher);
  transpose(b, a, ny, nx);
  slideRows(a, out, nx, ny, r, c, d, higher);
}

}  // namespace pcl_terrain::detail
