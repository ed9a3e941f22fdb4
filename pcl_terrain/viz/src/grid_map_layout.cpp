#include <pcl_terrain/viz/stepfield_views.h>

#include <pcl_terrain/viz/decision_overlay.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pcl_terrain::viz {
namespace {
// Margins [px]: tick labels and axis title left and below, the legend on the right.
constexpr int kLeft = 72, kRight = 200, kBottom = 56, kTopGap = 16;
}  // namespace

Rect GridMapLayout::cell(int ix, int iy) const {
  if (px_per_cell < 1.0 || ix < 0 || iy < 0 || ix >= cols || iy >= rows) return {};
  const int p = static_cast<int>(px_per_cell);
  return {plot.x0 + ix * p, plot.y1 - (iy + 1) * p, plot.x0 + (ix + 1) * p, plot.y1 - iy * p};
}

Eigen::Vector2d GridMapLayout::toPixel(double x, double y) const {
  return {plot.x0 + (x - origin_x) / resolution * px_per_cell,
          plot.y1 - (y - origin_y) / resolution * px_per_cell};
}

GridMapLayout gridMapLayout(const Heightfield& field, const ViewSettings& o) {
  if (field.empty()) throw std::invalid_argument("stepfield view: empty heightfield");
  return gridMapLayout(field.originX(), field.originY(), field.cols(), field.rows(),
                       field.getResolution(), o);
}

GridMapLayout gridMapLayout(double origin_x, double origin_y, int cols, int rows, double resolution,
                            const ViewSettings& o) {
  if (cols < 1 || rows < 1 || !(resolution > 0))
    throw std::invalid_argument("stepfield view: empty map extent");
  GridMapLayout L;
  L.cols = cols;
  L.rows = rows;
  L.origin_x = origin_x;
  L.origin_y = origin_y;
  L.resolution = resolution;
  const int top = headerHeight(o) + kTopGap;
  const int w = o.width - kLeft - kRight, h = o.height - top - kBottom;
  if (w < 40 || h < 40)
    throw std::invalid_argument("stepfield view: image too small (needs about 320x220 px)");
  double s = std::min(static_cast<double>(w) / L.cols, static_cast<double>(h) / L.rows);
  // Whole pixels per cell when they fit, so every cell has the same size and tests can count them.
  if (s >= 1.0) s = std::floor(s);
  L.px_per_cell = s;
  L.plot = {kLeft, top, kLeft + static_cast<int>(std::lround(L.cols * s)),
            top + static_cast<int>(std::lround(L.rows * s))};
  const int bx = L.plot.x1 + 24;
  // The bar keeps a readable height on flat maps; swatches go under it.
  const int bar_h = std::clamp(L.plot.height() - 90, 80, 300);
  L.legend = {bx, L.plot.y0, bx + 16, L.plot.y0 + bar_h};
  return L;
}

ViewSettings sizedForField(ViewSettings o, const Heightfield& field, int max_plot_px) {
  if (field.empty()) return o;
  const int longer = std::max(field.cols(), field.rows());
  const int p = std::clamp(max_plot_px / std::max(1, longer), 1, 8);
  o.width = kLeft + kRight + field.cols() * p;
  // Room for the legend (bar, label and three swatches) even when the map is flat.
  o.height = headerHeight(o) + kTopGap + kBottom + std::max(field.rows() * p, 420);
  o.width = std::max(o.width, 640);
  return o;
}

}  // namespace pcl_terrain::viz
