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

SquareGrid GroundSegmenter::layOutSquares(double size) const {
  // Over the voted points, which do not change between passes and steps.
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
  const double span_x = static_cast<double>(x1) - x0, span_y = static_cast<double>(y1) - y0;
  const double squares = (span_x / size + 1.0) * (span_y / size + 1.0);
  if (squares > kMaxSquares) size *= std::sqrt(squares / kMaxSquares) * 1.01;
  SquareGrid grid;
  grid.size = static_cast<float>(size);
  grid.inv = 1.f / grid.size;
  grid.x0 = x0;
  grid.y0 = y0;
  grid.nx = static_cast<int>(span_x / size) + 1;
  grid.ny = static_cast<int>(span_y / size) + 1;
  return grid;
}

bool GroundSegmenter::buildHeightGrid() {
  const std::uint32_t cells = layout_.numCells();
  const auto isGround = [&](std::size_t i) {
    return cell_of_[i] < cells && labels_[i] == kGroundLabel;
  };
  const SquareGrid grid = height_squares_;  // a copy: the label stores cannot alias it
  const std::size_t n_squares = grid.squares();
  const auto squareOf = [&](std::size_t i) { return grid.of(lx_[i], ly_[i]); };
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
  fillEmptySquares(height_grid_, grid);
  return true;
}

void GroundSegmenter::relabelBySurface() {
  const GroundSurfaceSettings& surface = settings_.surface;
  const std::uint32_t cells = layout_.numCells();
  const float above = static_cast<float>(surface.above);
  const float below = static_cast<float>(-std::min(surface.below, 1e30));
  height_squares_ = layOutSquares(surface.cell_size);
  const SquareGrid grid = height_squares_;  // a copy: the label stores cannot alias it
  for (int pass = 0; pass < surface.passes; ++pass) {
    if (!buildHeightGrid()) break;
    const float* heights = height_grid_.data();
    const PointView p = pointView();
    for (std::size_t i = 0; i < p.n; ++i) {
      if (p.cell[i] >= cells) continue;
      const float d = p.z[i] - grid.bilinear(heights, p.x[i], p.y[i]);
      p.label[i] = d <= above && d >= below ? kGroundLabel : 0;
    }
  }
  countCellGround();
}

void GroundSegmenter::countCellGround() {
  // The cells' ground counts follow the relabelled points.
  const std::uint32_t cells = layout_.numCells();
  for (GroundCell& g : grid_.cells) g.ground_points = 0;
  for (std::size_t i = 0; i < cell_of_.size(); ++i)
    if (cell_of_[i] < cells) grid_.cells[cell_of_[i]].ground_points += labels_[i];
}

}  // namespace pcl_terrain
