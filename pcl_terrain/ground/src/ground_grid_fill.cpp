// The hole filling the height grid (step 6) and the morphological surface (step 7) share: empty
// squares take the mean of their filled neighbours, ring by ring outwards from the filled ones.
#include "pcl_terrain/ground/ground_segmenter.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace pcl_terrain {

namespace {
// States of a square of the padded grid.
constexpr std::uint8_t kEmpty = 0, kFilled = 1, kQueued = 2, kBorder = 3;
}  // namespace

void GroundSegmenter::fillEmptySquares(std::vector<float>& values, const SquareGrid& grid) {
  // A ring reads only the squares filled before it, so the result does not depend on the order,
  // and each square is visited once (a sparse cloud's grid is mostly empty). NaN marks an empty
  // square; a grid with no filled square stays empty. The work is done on a copy with a border of
  // one square, so that a neighbour is a fixed offset away and needs no bounds check (step (7)
  // fills two grids of 1 m squares per cloud).
  const int nx = grid.nx, ny = grid.ny, px = nx + 2;
  const std::size_t padded = static_cast<std::size_t>(px) * (ny + 2);
  fill_values_.resize(padded);
  queued_.assign(padded, kBorder);
  for (int y = 0; y < ny; ++y) {
    const float* src = values.data() + static_cast<std::size_t>(y) * nx;
    float* dst = fill_values_.data() + static_cast<std::size_t>(y + 1) * px + 1;
    std::uint8_t* state = queued_.data() + static_cast<std::size_t>(y + 1) * px + 1;
    for (int x = 0; x < nx; ++x) {
      dst[x] = src[x];
      state[x] = std::isnan(src[x]) ? kEmpty : kFilled;
    }
  }
  const std::ptrdiff_t offsets[8] = {-px - 1, -px, -px + 1, -1, 1, px - 1, px, px + 1};
  // The first ring: the empty squares next to a filled one.
  ring_.clear();
  for (int y = 0; y < ny; ++y) {
    const std::size_t row = static_cast<std::size_t>(y + 1) * px + 1;
    for (int x = 0; x < nx; ++x) {
      const std::size_t q = row + x;
      if (queued_[q] != kEmpty) continue;
      bool next_to_filled = false;
      for (const std::ptrdiff_t o : offsets) next_to_filled |= queued_[q + o] == kFilled;
      if (next_to_filled) ring_.push_back(static_cast<std::uint32_t>(q));
    }
  }
  for (const std::uint32_t q : ring_) queued_[q] = kQueued;
  while (!ring_.empty()) {
    height_next_.resize(ring_.size());
    next_ring_.clear();
    for (std::size_t k = 0; k < ring_.size(); ++k) {
      const std::size_t q = ring_[k];
      float sum = 0.f;
      int count = 0;
      for (const std::ptrdiff_t o : offsets) {
        const std::size_t m = q + o;
        if (queued_[m] == kFilled) {
          sum += fill_values_[m];
          ++count;
        } else if (queued_[m] == kEmpty) {
          queued_[m] = kQueued;
          next_ring_.push_back(static_cast<std::uint32_t>(m));
        }
      }
      height_next_[k] = sum / static_cast<float>(count);  // count >= 1: queued by a filled one
    }
    for (std::size_t k = 0; k < ring_.size(); ++k) {
      fill_values_[ring_[k]] = height_next_[k];
      queued_[ring_[k]] = kFilled;
    }
    ring_.swap(next_ring_);
  }
  for (int y = 0; y < ny; ++y) {
    const float* src = fill_values_.data() + static_cast<std::size_t>(y + 1) * px + 1;
    std::copy(src, src + nx, values.data() + static_cast<std::size_t>(y) * nx);
  }
}

}  // namespace pcl_terrain
