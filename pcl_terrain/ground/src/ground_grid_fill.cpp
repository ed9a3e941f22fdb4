// The hole filling the height grid (step 6) and the morphological surface (step 7) share: empty
// squares take the mean of their filled neighbours, ring by ring outwards from the filled ones.
#include "pcl_terrain/ground/ground_segmenter.h"

#include <cmath>

namespace pcl_terrain {

void GroundSegmenter::fillEmptySquares(std::vector<float>& values, const SquareGrid& grid) {
  // A ring reads only the squares filled before it, so the result does not depend on the order,
  // and each square is visited once (a sparse cloud's grid is mostly empty). NaN marks an empty
  // square; a grid with no filled square stays empty.
  const int nx = grid.nx, ny = grid.ny;
  const std::size_t n_squares = grid.squares();
  const auto neighbours = [&](int x, int y, auto&& visit) {
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int mx = x + dx, my = y + dy;
        if ((dx || dy) && mx >= 0 && my >= 0 && mx < nx && my < ny)
          visit(static_cast<std::size_t>(my) * nx + mx);
      }
  };
  const auto filled = [&](std::size_t q) { return !std::isnan(values[q]); };
  queued_.assign(n_squares, 0);
  for (std::size_t q = 0; q < n_squares; ++q) queued_[q] = filled(q);
  // The first ring: the empty squares next to a filled one (a row-major sweep, no division).
  ring_.clear();
  for (int y = 0; y < ny; ++y)
    for (int x = 0; x < nx; ++x) {
      const std::size_t q = static_cast<std::size_t>(y) * nx + x;
      if (queued_[q]) continue;
      bool next_to_filled = false;
      neighbours(x, y, [&](std::size_t m) { next_to_filled = next_to_filled || filled(m); });
      if (next_to_filled) ring_.push_back(static_cast<std::uint32_t>(q));
    }
  for (const std::uint32_t q : ring_) queued_[q] = 1;
  while (!ring_.empty()) {
    height_next_.resize(ring_.size());
    next_ring_.clear();
    for (std::size_t k = 0; k < ring_.size(); ++k) {
      const int x = static_cast<int>(ring_[k] % nx), y = static_cast<int>(ring_[k] / nx);
      float sum = 0.f;
      int count = 0;
      neighbours(x, y, [&](std::size_t m) {
        if (filled(m)) {
          sum += values[m];
          ++count;
        } else if (!queued_[m]) {
          queued_[m] = 1;
          next_ring_.push_back(static_cast<std::uint32_t>(m));
        }
      });
      height_next_[k] = sum / static_cast<float>(count);  // count >= 1: queued by a filled one
    }
    for (std::size_t k = 0; k < ring_.size(); ++k) values[ring_[k]] = height_next_[k];
    ring_.swap(next_ring_);
  }
}

}  // namespace pcl_terrain
