// Step (7) of the ground segmentation, for survey clouds: relabel the voted points by their height
// over a provisional ground surface found by morphology, after Pingel et al. (2013)'s simple
// morphological filter. The cells' 2 m band keeps low vegetation and low roofs as ground (type II),
// and a cell refused on steep broken terrain loses its ground (type I); the lowest point of every
// square, opened with growing windows, follows the terrain under both.
#include "pcl_terrain/ground/ground_segmenter.h"

#include "ground_internal.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pcl_terrain {

namespace {
constexpr std::uint8_t kEmptySquare = 2;   // no voted point in it
constexpr std::uint8_t kObjectSquare = 1;  // an opening lowered it by more than the slope allows
}  // namespace

void GroundSegmenter::openProgressively() {
  // morph_surface_ holds the filled minimum grid. Each opening starts from the one before (the
  // surface only goes down), and a square it lowers by more than slope x radius stands on
  // something: terrain of that slope is not lowered by more under a window of that radius.
  const GroundMorphologySettings& m = settings_.morphology;
  const SquareGrid& grid = morph_squares_;
  const std::size_t n = grid.squares();
  for (auto* v : {&morph_open_, &morph_a_, &morph_b_, &morph_c_, &morph_d_}) v->resize(n);
  const int max_r = static_cast<int>(std::floor(m.max_window / grid.size + 1e-6));
  const int step = std::max(1, static_cast<int>(std::lround(m.window_step / grid.size)));
  for (int r = std::min(step, max_r); r >= 1 && r <= max_r; r += step) {
    detail::openSquares(morph_surface_.data(), morph_open_.data(), grid.nx, grid.ny, r,
                        morph_a_.data(), morph_b_.data(), morph_c_.data(), morph_d_.data());
    const float drop = static_cast<float>(m.slope * r * grid.size);
    for (std::size_t q = 0; q < n; ++q)
      if (morph_surface_[q] - morph_open_[q] > drop) morph_object_[q] |= kObjectSquare;
    morph_surface_.swap(morph_open_);
  }
}

void GroundSegmenter::relabelByMorphology() {
  const GroundMorphologySettings& m = settings_.morphology;
  const std::uint32_t cells = layout_.numCells();
  morph_squares_ = layOutSquares(m.cell_size);
  const SquareGrid grid = morph_squares_;  // a copy: the label stores cannot alias it
  const std::size_t n = grid.squares();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  // The lowest voted point of every square; empty squares are filled from their neighbours.
  morph_min_.assign(n, std::numeric_limits<float>::infinity());
  for (std::size_t i = 0; i < cell_of_.size(); ++i) {
    if (cell_of_[i] >= cells) continue;
    float& lowest = morph_min_[grid.of(lx_[i], ly_[i])];
    lowest = std::min(lowest, lz_[i]);
  }
  morph_object_.assign(n, 0);
  for (std::size_t q = 0; q < n; ++q)
    if (std::isinf(morph_min_[q])) {
      morph_min_[q] = nan;
      morph_object_[q] = kEmptySquare;
    }
  morph_surface_ = morph_min_;
  fillEmptySquares(morph_surface_, grid);
  openProgressively();
  // The provisional surface: the lowest points of the squares that stand on nothing, filled across
  // the others. Nothing left (every square raised): keep the labels.
  std::size_t kept = 0;
  for (std::size_t q = 0; q < n; ++q) {
    morph_surface_[q] = morph_object_[q] ? nan : morph_min_[q];
    kept += morph_object_[q] == 0;
  }
  if (kept == 0) return;
  fillEmptySquares(morph_surface_, grid);
  // Its slope [m/m] by central differences (one-sided at the borders): on a slope a point lies
  // farther from the interpolated surface, so the threshold grows with it.
  morph_slope_.resize(n);
  const auto at = [&](int x, int y) {
    return morph_surface_[static_cast<std::size_t>(y) * grid.nx + x];
  };
  for (int y = 0; y < grid.ny; ++y)
    for (int x = 0; x < grid.nx; ++x) {
      const int xa = std::max(0, x - 1), xb = std::min(grid.nx - 1, x + 1);
      const int ya = std::max(0, y - 1), yb = std::min(grid.ny - 1, y + 1);
      const float gx = xb > xa ? (at(xb, y) - at(xa, y)) / (grid.size * (xb - xa)) : 0.f;
      const float gy = yb > ya ? (at(x, yb) - at(x, ya)) / (grid.size * (yb - ya)) : 0.f;
      morph_slope_[static_cast<std::size_t>(y) * grid.nx + x] = std::sqrt(gx * gx + gy * gy);
    }
  // Every voted point by its height over the surface; the cells' labels choose the threshold.
  const float above_object = static_cast<float>(m.threshold),
              above_ground = static_cast<float>(m.ground_threshold),
              scalar = static_cast<float>(m.scalar),
              below = static_cast<float>(-std::min(m.below, 1e30));
  const float* surface = morph_surface_.data();
  const float* slope = morph_slope_.data();
  const PointView p = pointView();
  for (std::size_t i = 0; i < p.n; ++i) {
    if (p.cell[i] >= cells) continue;
    const float d = p.z[i] - grid.bilinear(surface, p.x[i], p.y[i]);
    const float above = (p.label[i] == kGroundLabel ? above_ground : above_object) +
                        scalar * slope[grid.of(p.x[i], p.y[i])];
    p.label[i] = d <= above && d >= below ? kGroundLabel : 0;
  }
  countCellGround();
}

}  // namespace pcl_terrain
