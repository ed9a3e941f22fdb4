#include <pcl_terrain/viz/traversability_map_view.h>

#include <pcl_terrain/viz/color_bar.h>
#include <pcl_terrain/viz/palette.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace pcl_terrain::viz {

namespace {
constexpr Rgb kUnknownCell{215, 215, 215}, kPath{30, 90, 220};

std::uint8_t mix(double a, double b, double f) {
  return static_cast<std::uint8_t>(std::lround(a + f * (b - a)));
}

// The largest of ..., 0.5, 1, 2, 5, 10, 20, ... m at most v (the scale bar's length).
double niceBelow(double v) {
  double best = 0.001;
  for (double step = 0.001; step <= v; step *= 10.0)
    for (const double k : {1.0, 2.0, 5.0})
      if (k * step <= v) best = k * step;
  return best;
}
}  // namespace

Rgb costColour(float cost) {
  if (std::isnan(cost)) return kUnknownCell;
  const double c = std::clamp(static_cast<double>(cost), 0.0, 1.0);
  if (c >= 1.0) return {150, 20, 20};  // lethal: darker than the ramp's end, so walls stand out
  // green (0) -> yellow (0.5) -> red (1)
  if (c < 0.5) return {mix(60, 240, 2 * c), mix(170, 210, 2 * c), mix(70, 60, 2 * c)};
  return {mix(240, 215, 2 * c - 1), mix(210, 50, 2 * c - 1), mix(60, 40, 2 * c - 1)};
}

Canvas renderTraversabilityMap(const TraversabilityMap& map,
                               const TraversabilityMapViewSettings& o) {
  if (o.max_side < 100) throw std::invalid_argument("map view: max_side must be at least 100 px");
  const int cols = map.cols(), rows = map.rows();
  const double px_per_cell = static_cast<double>(o.max_side) / std::max(cols, rows);
  const int w = std::max(1, static_cast<int>(std::lround(cols * px_per_cell)));
  const int h = std::max(1, static_cast<int>(std::lround(rows * px_per_cell)));
  const int left = 20, top = 56, legend = 250;
  Canvas canvas(left + w + legend, std::max(top + h + 20, top + 420));
  const float* cost = map.layer(MapLayer::Cost);
  for (int v = 0; v < h; ++v) {
    const int row = std::min(rows - 1, static_cast<int>((h - 1 - v) / px_per_cell));  // north up
    for (int u = 0; u < w; ++u) {
      const int col = std::min(cols - 1, static_cast<int>(u / px_per_cell));
      canvas.set(left + u, top + v, costColour(cost[map.storageIndex(col, row)]));
    }
  }
  const Rect area{left, top, left + w, top + h};
  canvas.frame(area, palette::kInk);
  // The path: sensor positions joined, the last one as a dot.
  const double px_per_m = px_per_cell / map.resolution();
  auto toPx = [&](const Eigen::Vector3d& p) {
    return Eigen::Vector2d(left + (p.x() - map.originX()) * px_per_m,
                           top + h - (p.y() - map.originY()) * px_per_m);
  };
  const auto& path = map.path();
  for (std::size_t k = 1; k < path.size(); ++k) {
    const Eigen::Vector2d a = toPx(path[k - 1]), b = toPx(path[k]);
    canvas.line(a.x(), a.y(), b.x(), b.y(), kPath, 3);
  }
  if (!path.empty()) {
    const Eigen::Vector2d e = toPx(path.back());
    canvas.fill({static_cast<int>(e.x()) - 4, static_cast<int>(e.y()) - 4,
                 static_cast<int>(e.x()) + 5, static_cast<int>(e.y()) + 5},
                kPath);
  }
  TextStyle title;
  title.size = 15;
  title.bold = true;
  canvas.text(o.title, left, 8, title);
  TextStyle sub;
  sub.size = 12;
  canvas.text(o.subtitle, left, 30, sub);
  // Legend: the cost ramp as a colour bar, then what is not a cost.
  const int lx = area.x1 + 24;
  drawColorBar(
      canvas, {lx, top + 4, lx + 22, top + 184}, 0.0, 1.0,
      [](double v) { return costColour(static_cast<float>(std::min(v, 0.999))); },
      "cost (0 free, 1 lethal)");
  int y = top + 226;
  y = drawSwatch(canvas, lx, y, costColour(1.f), "obstacle (cost 1)");
  y = drawSwatch(canvas, lx, y, kUnknownCell, "unknown (not seen)");
  canvas.line(lx, y + 8, lx + 16, y + 8, kPath, 3);
  canvas.text("robot path", lx + 22, y + 1, sub);
  y += 34;
  // Scale bar: the longest nice length that fits the legend's column.
  const double bar_m = niceBelow((legend - 90) / px_per_m);
  const int bar_px = static_cast<int>(std::lround(bar_m * px_per_m));
  canvas.fill({lx, y, lx + bar_px, y + 5}, palette::kInk);
  char label[64];
  std::snprintf(label, sizeof(label), "%g m", bar_m);
  canvas.text(label, lx + bar_px + 6, y - 3, sub);
  std::snprintf(label, sizeof(label), "%g m x %g m, %g m cells", cols * map.resolution(),
                rows * map.resolution(), map.resolution());
  canvas.text(label, lx, y + 22, sub);
  canvas.text("north (+y) up, map frame", lx, y + 40, sub);
  return canvas;
}

}  // namespace pcl_terrain::viz
