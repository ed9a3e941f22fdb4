// Step (6) of the ground segmentation: relabel the voted points by their height over a grid of
// ground heights built from the labels of steps (1)-(5). A cell's plane cannot follow a hillside
// that bends within the cell; the grid of the ground points' median heights can, and it is filled
// across the cells that were refused from the ground around them.
#include "pcl_terrain/ground/ground_segmenter.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pcl_terrain {

namespace {
// The grid's side is bounded, so that a small square over a large cloud cannot exhaust memory:
// the squares grow until the grid fits (2048 x 2048 squares at most, about 40 MB of buffers).
constexpr double kMaxSquares = 2048.0 * 2048.0;
}  // namespace

void GroundSegmenter::layOutHeightGrid() {
  // The voted points do not change between passes, so neither does the grid's extent.
  float x0 = std::numeric_limits<float>::max(), y0 = x0;
  float x1 = std::numeric_limits<float>::lowest(), y1 = x1;
  const std::uint32_t cells = layout_.numCells();
  for (std::size_t i = 0; i < cell_of_.size(); ++i) {
    if (cell_of_[i] >= cells) continue;
    x0 = std::min(x0, lx_[i]);
    x1 = std::max(x1, lx_[i]);
    y0 = std::min(y0, ly_[i]);
    y1 = std::max(y1, ly_[i]);
  }
  double size = settings_.surface.cell_size;
  const double span_x = static_cast<double>(x1) - x0, span_y = static_cast<double>(y1) - y0;
  const double squares = (span_x / size + 1.0) * (span_y / size + 1.0);
  if (squares > kMaxSquares) size *= std::sqrt(squares / kMaxSquares) * 1.01;
  grid_size_ = static_cast<float>(size);
  grid_x0_ = x0;
  grid_y0_ = y0;
  grid_nx_ = static_cast<int>(span_x / size) + 1;
  grid_ny_ = static_cast<int>(span_y / size) + 1;
}

bool GroundSegmenter::buildHeightGrid() {
  const std::uint32_t cells = layout_.numCells();
  const auto isGround = [&](std::size_t i) {
    return cell_of_[i] < cells && labels_[i] == kGroundLabel;
  };
  const std::size_t n_squares = static_cast<std::size_t>(grid_nx_) * grid_ny_;
  const float inv = 1.f / grid_size_;
  const auto squareOf = [&](std::size_t i) {
    const int ix = std::min(static_cast<int>((lx_[i] - grid_x0_) * inv), grid_nx_ - 1);
    const int iy = std::min(static_cast<int>((ly_[i] - grid_y0_) * inv), grid_ny_ - 1);
    return static_cast<std::size_t>(iy) * grid_nx_ + ix;
  };
  // The ground heights sorted by square (counting sort), then each square's median.
  square_begin_.assign(n_squares + 1, 0);
  for (std::size_t i = 0; i < cell_of_.size(); ++i)
    if (isGround(i)) ++square_begin_[squareOf(i) + 1];
  for (std::size_t q = 0; q < n_squares; ++q) square_begin_[q + 1] += square_begin_[q];
  if (square_begin_.back() == 0) return false;  // nothing to build a surface from: keep the labels
  square_z_.resize(square_begin_.back());
  square_cursor_.assign(square_begin_.begin(), square_begin_.end() - 1);
  for (std::size_t i = 0; i < cell_of_.size(); ++i)
    if (isGround(i)) square_z_[square_cursor_[squareOf(i)]++] = lz_[i];
  height_grid_.assign(n_squares, std::numeric_limits<float>::quiet_NaN());
  for (std::size_t q = 0; q < n_squares; ++q) {
    float* first = square_z_.data() + square_begin_[q];
    float* last = square_z_.data() + square_begin_[q + 1];
    if (first == last) continue;
    float* mid = first + (last - first) / 2;
    std::nth_element(first, mid, last);
    height_grid_[q] = *mid;
  }
  // Empty squares take the mean of their filled neighbours, ring by ring outwards from the filled
  // ones: a ring reads only the squares filled before it, so the result does not depend on the
  // order, and each square is visited once (a sparse cloud's grid is mostly empty).
  const auto neighbours = [&](int x, int y, auto&& visit) {
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int nx = x + dx, ny = y + dy;
        if ((dx || dy) && nx >= 0 && ny >= 0 && nx < grid_nx_ && ny < grid_ny_)
          visit(static_cast<std::size_t>(ny) * grid_nx_ + nx);
      }
  };
  const auto filled = [&](std::size_t q) { return !std::isnan(height_grid_[q]); };
  queued_.assign(n_squares, 0);
  for (std::size_t q = 0; q < n_squares; ++q) queued_[q] = filled(q);
  // The first ring: the empty squares next to a filled one (a row-major sweep, no division).
  ring_.clear();
  for (int y = 0; y < grid_ny_; ++y)
    for (int x = 0; x < grid_nx_; ++x) {
      const std::size_t q = static_cast<std::size_t>(y) * grid_nx_ + x;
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
      const int x = static_cast<int>(ring_[k] % grid_nx_),
                y = static_cast<int>(ring_[k] / grid_nx_);
      float sum = 0.f;
      int count = 0;
      neighbours(x, y, [&](std::size_t m) {
        if (filled(m)) {
          sum += height_grid_[m];
          ++count;
        } else if (!queued_[m]) {
          queued_[m] = 1;
          next_ring_.push_back(static_cast<std::uint32_t>(m));
        }
      });
      height_next_[k] = sum / static_cast<float>(count);  // count >= 1: queued by a filled one
    }
    for (std::size_t k = 0; k < ring_.size(); ++k) height_grid_[ring_[k]] = height_next_[k];
    ring_.swap(next_ring_);
  }
  return true;
}

void GroundSegmenter::relabelBySurface() {
  const GroundSurfaceSettings& surface = settings_.surface;
  const std::uint32_t cells = layout_.numCells();
  const float above = static_cast<float>(surface.above);
  const float below = static_cast<float>(-std::min(surface.below, 1e30));
  layOutHeightGrid();
  for (int pass = 0; pass < surface.passes; ++pass) {
    if (!buildHeightGrid()) return;
    const auto at = [&](int x, int y) {
      x = std::clamp(x, 0, grid_nx_ - 1);
      y = std::clamp(y, 0, grid_ny_ - 1);
      return height_grid_[static_cast<std::size_t>(y) * grid_nx_ + x];
    };
    const float inv = 1.f / grid_size_;
    for (std::size_t i = 0; i < cell_of_.size(); ++i) {
      if (cell_of_[i] >= cells) continue;
      // Bilinear between the squares' centres.
      const float fx = (lx_[i] - grid_x0_) * inv - 0.5f, fy = (ly_[i] - grid_y0_) * inv - 0.5f;
      const int ix = static_cast<int>(std::floor(fx)), iy = static_cast<int>(std::floor(fy));
      const float ax = fx - static_cast<float>(ix), ay = fy - static_cast<float>(iy);
      const float h = (1.f - ay) * ((1.f - ax) * at(ix, iy) + ax * at(ix + 1, iy)) +
                      ay * ((1.f - ax) * at(ix, iy + 1) + ax * at(ix + 1, iy + 1));
      const float d = lz_[i] - h;
      labels_[i] = d <= above && d >= below ? kGroundLabel : 0;
    }
  }
  // The cells' ground counts follow the new labels.
  for (GroundCell& g : grid_.cells) g.ground_points = 0;
  for (std::size_t i = 0; i < cell_of_.size(); ++i)
    if (cell_of_[i] < cells) grid_.cells[cell_of_[i]].ground_points += labels_[i];
}

}  // namespace pcl_terrain
