#include <pcl_terrain/viz/histogram_view.h>

#include <pcl_terrain/viz/axis_ticks.h>
#include <pcl_terrain/viz/color_bar.h>
#include <pcl_terrain/viz/decision_overlay.h>
#include <pcl_terrain/viz/palette.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace pcl_terrain::viz {
namespace {

constexpr int kLeft = 64, kRight = 150, kBottom = 70, kTopGap = 16;

std::string degrees(double rad) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g deg", std::round(rad2deg(rad) * 100.0) / 100.0);
  return buf;
}

// Column/row edge c of n over a span [a, a + len): integer cells when they fit, else fractional.
int edge(int a, int len, int n, int c) {
  return a + static_cast<int>((static_cast<long long>(c) * len) / n);
}

void drawLeftAxis(Canvas& c, const PlaneHoughSpace& s, const HistogramLayout& L) {
  const auto& p = s.parameters();
  TextStyle tick;
  tick.size = 11;
  const double d_hi = p.d_min + s.numDistanceBins() * p.d_resolution;
  const std::vector<double> ticks = niceTicks(p.d_min, d_hi, std::max(2, L.plot.height() / 40));
  const double step = ticks.size() > 1 ? ticks[1] - ticks[0] : 1.0;
  for (double d : ticks) {
    const int y = L.plot.y0 +
                  static_cast<int>(std::lround((d - p.d_min) / (d_hi - p.d_min) * L.plot.height()));
    c.line(L.plot.x0 - 6, y, L.plot.x0 - 1, y, palette::kInk);
    c.text(formatTick(d, step), L.plot.x0 - 9, y, tick, HAlign::Right, VAlign::Center);
  }
  TextStyle title;
  title.size = 12;
  title.angle_deg = 90;
  c.text("d [m] (bin edges), downward", 8, L.plot.cy(), title, HAlign::Left, VAlign::Center);
}

void drawBottomAxis(Canvas& c, const PlaneHoughSpace& s, const HistogramLayout& L) {
  const int nx = s.numRhoX(), ny = s.numRhoY();
  TextStyle small;
  small.size = 10;
  TextStyle block;
  block.size = 11;
  block.bold = true;
  const int y_axis = L.plot.y1;
  const int ix0 = std::max(0, s.rhoXIndex(0.0));
  // rho_x labels: zero in every block first, then the ends, then the rest, each only where it
  // collides with no label placed before (across blocks too, so ends may spill into a gap).
  std::vector<int> order{ix0, 0, nx - 1};
  for (int i = 0; i < nx; ++i) order.push_back(i);
  const auto column_x = [&](int col) {
    return (edge(L.plot.x0, L.plot.width(), L.columns, col) +
            edge(L.plot.x0, L.plot.width(), L.columns, col + 1)) /
           2;
  };
  std::vector<Rect> used;
  for (int ix : order)
    for (int iy = 0; iy < ny; ++iy) {
      const int x = column_x(iy * nx + ix);
      const std::string label = std::to_string(static_cast<int>(std::lround(rad2deg(s.rhoX(ix)))));
      Rect r = c.measure(label, small);
      r = {x - r.width() / 2 - 2, y_axis + 4, x + (r.width() + 1) / 2 + 2, y_axis + 4 + r.height()};
      bool clash = r.x0 < L.plot.x0 - 20 || r.x1 > L.plot.x1 + 20;
      for (const Rect& u : used) clash |= !(r.x1 <= u.x0 || r.x0 >= u.x1);
      if (clash) continue;
      used.push_back(r);
      c.text(label, x, y_axis + 4, small, HAlign::Center);
    }
  int last_block_label_end = -1000000;
  for (int iy = 0; iy < ny; ++iy) {
    const int bx0 = edge(L.plot.x0, L.plot.width(), L.columns, iy * nx);
    const int bx1 = edge(L.plot.x0, L.plot.width(), L.columns, (iy + 1) * nx);
    c.line(bx0, y_axis, bx0, y_axis + 30,
           palette::kInk);  // block separators run through both label rows
    if (iy == ny - 1) c.line(bx1, y_axis, bx1, y_axis + 30, palette::kInk);
    if (bx1 - bx0 >= 3 * nx)
      for (int ix = 0; ix < nx; ++ix)
        c.line(column_x(iy * nx + ix), y_axis, column_x(iy * nx + ix), y_axis + 3, palette::kFaint);
    const std::string name = degrees(s.rhoY(iy));
    if (c.measure(name, block).width() < bx1 - bx0 - 2) {
      c.text(name, (bx0 + bx1) / 2, y_axis + 18, block, HAlign::Center);
      continue;
    }
    // Narrow blocks (fine angle grids): label only rho_y at "nice" multiples, and only where the
    // label does not run into the previous one.
    const double deg = rad2deg(s.rhoY(iy));
    const std::vector<double> nice =
        niceTicks(rad2deg(s.rhoY(0)), rad2deg(s.rhoY(ny - 1)), std::max(2, L.plot.width() / 70));
    const double step = nice.size() > 1 ? nice[1] - nice[0] : 0.0;
    if (step <= 0 || std::abs(deg / step - std::round(deg / step)) > 1e-6) continue;
    const std::string shortname = std::to_string(static_cast<int>(std::lround(deg)));
    const int half = c.measure(shortname, block).width() / 2 + 3;
    const int x = (bx0 + bx1) / 2;
    if (x - half < last_block_label_end) continue;
    c.text(shortname, x, y_axis + 18, block, HAlign::Center);
    last_block_label_end = x + half;
  }
  TextStyle title;
  title.size = 12;
  c.text("rho_x [deg] (small, fastest) inside blocks of rho_y [deg] (bold)", L.plot.cx(),
         y_axis + 38, title, HAlign::Center);
}

void drawLegend(Canvas& c, const HistogramLayout& L, double peak_level, std::size_t peaks,
                double t_m) {
  const Rect bar = L.color_bar;
  drawColorBar(
      c, bar, 0.0, peak_level, [peak_level](double v) { return palette::binGrey(v, peak_level); },
      "hits");
  TextStyle label;
  label.size = 11;
  // Swatches above the bar: white peaks, the floor frame, the bin_max arrow.
  int y = L.plot.y0;
  const Rect white{bar.x0, y, bar.x1, y + 14};
  c.fill(white, palette::kPeak);
  c.frame(white, palette::kInk);
  char buf[64];
  std::snprintf(buf, sizeof buf, "> %.3g max (%zu)", t_m, peaks);
  c.text(buf, bar.x1 + 6, white.cy(), label, HAlign::Left, VAlign::Center);
  y += 24;
  const Rect floor{bar.x0 + 2, y + 2, bar.x1 - 2, y + 12};
  c.frame(floor, palette::kFloorFrame, 2);
  c.text("floor bin", bar.x1 + 6, floor.cy(), label, HAlign::Left, VAlign::Center);
  y += 24;
  c.triangle(bar.x0, y, bar.x1, y, bar.cx(), y + 10, palette::kMaxMarker);
  c.text("bin_max", bar.x1 + 6, y + 5, label, HAlign::Left, VAlign::Center);
}

}  // namespace

Rect HistogramLayout::cell(const PlaneHoughSpace& space, const HoughBin& b) const {
  if (!b.valid() || columns <= 0 || rows <= 0) return {};
  const int col = static_cast<int>(space.anglePairIndex(b.rho_x_index, b.rho_y_index));
  return {edge(plot.x0, plot.width(), columns, col),
          edge(plot.y0, plot.height(), rows, b.distance_index),
          edge(plot.x0, plot.width(), columns, col + 1),
          edge(plot.y0, plot.height(), rows, b.distance_index + 1)};
}

HistogramLayout histogramLayout(const PlaneHoughSpace& space, const ViewSettings& o) {
  HistogramLayout L;
  L.columns = static_cast<int>(space.numAnglePairs());
  L.rows = space.numDistanceBins();
  const int top = headerHeight(o) + kTopGap;
  int w = o.width - kLeft - kRight, h = o.height - top - kBottom;
  if (w < 40 || h < 40)
    throw std::invalid_argument("histogram view: image too small (needs about 300x200 px)");
  // Whole pixels per cell when they fit, so every cell of a picture has the same size.
  if (w >= L.columns) w = (w / L.columns) * L.columns;
  if (h >= L.rows) h = (h / L.rows) * L.rows;
  L.plot = {kLeft, top, kLeft + w, top + h};
  const int bx = L.plot.x1 + 18;
  L.color_bar = {bx, L.plot.y0 + 80, bx + 16, std::max(L.plot.y0 + 120, L.plot.y1 - 16)};
  return L;
}

Canvas renderHistogram(const PlaneHoughSpace& s, const ViewSettings& o) {
  const HistogramLayout L = histogramLayout(s, o);
  Canvas c(o.width, o.height, palette::kBackground);
  const HoughBin max_bin = s.maxBin();
  const double max_hits = max_bin.valid() ? s.count(max_bin) : 0.0;
  const double peak_level = o.thresholds.t_m * max_hits;
  const std::vector<std::uint32_t>& counts = s.counts();
  const int nd = s.numDistanceBins();
  // One pass over pixels (not cells) so that spaces with more bins than pixels still draw.
  for (int y = L.plot.y0; y < L.plot.y1; ++y) {
    const int id =
        static_cast<int>((static_cast<long long>(y - L.plot.y0) * L.rows) / L.plot.height());
    for (int x = L.plot.x0; x < L.plot.x1; ++x) {
      const long long col = (static_cast<long long>(x - L.plot.x0) * L.columns) / L.plot.width();
      const double hits = counts[static_cast<std::size_t>(col) * nd + id];
      c.set(
          x, y,
          max_hits > 0 && hits > peak_level ? palette::kPeak : palette::binGrey(hits, peak_level));
    }
  }
  c.frame(L.plot, palette::kInk);
  const std::size_t peaks = max_hits > 0 ? s.binsAbove(o.thresholds.t_m) : 0;
  if (o.floor_bin.valid()) {
    const Rect f = L.cell(s, o.floor_bin);
    // Two pixels wide just outside the cell, so the cell's own shade stays readable.
    c.frame(f, palette::kFloorFrame, 2);
  }
  char sub[256];
  if (max_bin.valid()) {
    const Rect m = L.cell(s, max_bin);
    c.triangle(m.cx() - 7, L.plot.y0 - 13, m.cx() + 7, L.plot.y0 - 13, m.cx(), L.plot.y0 - 2,
               palette::kMaxMarker);
    c.triangle(L.plot.x1 + 13, m.cy() - 7, L.plot.x1 + 13, m.cy() + 7, L.plot.x1 + 2, m.cy(),
               palette::kMaxMarker);
    std::snprintf(sub, sizeof sub,
                  "bin_max (%s, %s, %.2f m) = %.0f hits; %zu bins > t_m*max = %.1f; %llu votes",
                  degrees(s.rhoX(max_bin.rho_x_index)).c_str(),
                  degrees(s.rhoY(max_bin.rho_y_index)).c_str(),
                  s.distanceBinCenter(max_bin.distance_index), max_hits, peaks, peak_level,
                  static_cast<unsigned long long>(s.totalVotes()));
  } else {
    std::snprintf(sub, sizeof sub, "empty accumulator: no vote landed inside the space");
  }
  drawHeader(c, o, "Hough histogram", sub);
  drawLeftAxis(c, s, L);
  drawBottomAxis(c, s, L);
  drawLegend(c, L, peak_level, peaks, o.thresholds.t_m);
  return c;
}

}  // namespace pcl_terrain::viz
