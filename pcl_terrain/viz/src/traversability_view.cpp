#include <pcl_terrain/viz/traversability_view.h>

#include <pcl_terrain/viz/color_bar.h>
#include <pcl_terrain/viz/palette.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace pcl_terrain::viz {

namespace {
constexpr Rgb kFloor{60, 170, 75}, kRamp{170, 205, 60}, kStep{245, 160, 40}, kObstacle{215, 45, 40},
    kUnknown{200, 200, 200}, kEmpty{255, 255, 255}, kCellEdge{235, 235, 235}, kRing{120, 120, 120};

Rgb darker(Rgb c) {
  return {static_cast<std::uint8_t>(c.r / 2), static_cast<std::uint8_t>(c.g / 2),
          static_cast<std::uint8_t>(c.b / 2)};
}

// The smallest of 1, 2, 5, 10, 20, 50, ... m at least v.
double niceAbove(double v) {
  double step = 1.0;
  while (true) {
    for (const double k : {1.0, 2.0, 5.0})
      if (k * step >= v) return k * step;
    step *= 10.0;
  }
}

// Half the map: the farthest cell that holds points, rounded up to a nice length.
double farthestCell(const TraversabilityGrid& grid) {
  double reach = 1.0;
  for (std::uint32_t c = 0; c < grid.cells.size(); ++c)
    if (grid.cells[c].points > 0)
      reach = std::max(reach, grid.layout.ringOuter(grid.layout.ringOf(c)));
  return niceAbove(reach);
}
}  // namespace

Rgb traversabilityColour(const GroundCell& g) {
  if (g.points == 0) return kEmpty;
  Rgb c = kUnknown;
  switch (g.cell_class) {
    case GroundCellClass::Floor:
      c = kFloor;
      break;
    case GroundCellClass::Ramp:
      c = kRamp;
      break;
    case GroundCellClass::Step:
      c = kStep;
      break;
    case GroundCellClass::Obstacle:
      return kObstacle;
    case GroundCellClass::Unknown:
      return kUnknown;
  }
  return g.passable ? c : darker(c);
}

Canvas renderTraversabilityGrid(const TraversabilityGrid& grid,
                                const TraversabilityViewSettings& o) {
  if (o.map_size < 100)
    throw std::invalid_argument("traversability view: map_size must be at least 100 px");
  const int top = 56, left = 16, legend = 250;
  Canvas canvas(left + o.map_size + legend, top + o.map_size + 40, palette::kBackground);
  const double reach = o.reach > 0 ? o.reach : farthestCell(grid);
  const double px_per_m = o.map_size / (2.0 * reach);
  const Eigen::Vector2d sensor = grid.sensor_position.head<2>();
  // Pixel (u, v) -> robot frame: x forward is up, y left is left, the sensor at the centre.
  auto cellOfPixel = [&](int u, int v) {
    const double x = sensor.x() + (o.map_size / 2.0 - (v + 0.5)) / px_per_m;
    const double y = sensor.y() + (o.map_size / 2.0 - (u + 0.5)) / px_per_m;
    return grid.cellAt(x, y);
  };
  std::vector<std::uint32_t> row_above(static_cast<std::size_t>(o.map_size),
                                       PolarZoneLayout::kNoCell);
  for (int v = 0; v < o.map_size; ++v) {
    std::uint32_t left_cell = PolarZoneLayout::kNoCell;
    for (int u = 0; u < o.map_size; ++u) {
      const std::uint32_t c = cellOfPixel(u, v);
      Rgb colour = c == PolarZoneLayout::kNoCell ? kEmpty : traversabilityColour(grid.cells[c]);
      // Faint cell outlines where the cell changes, only between cells that hold points.
      const bool edge =
          (u > 0 && c != left_cell) || (v > 0 && c != row_above[static_cast<std::size_t>(u)]);
      if (edge && c != PolarZoneLayout::kNoCell && grid.cells[c].points > 0)
        colour = colour == kEmpty ? kCellEdge
                                  : Rgb{static_cast<std::uint8_t>(colour.r * 0.85),
                                        static_cast<std::uint8_t>(colour.g * 0.85),
                                        static_cast<std::uint8_t>(colour.b * 0.85)};
      canvas.set(left + u, top + v, colour);
      left_cell = c;
      row_above[static_cast<std::size_t>(u)] = c;
    }
  }
  const Rect map{left, top, left + o.map_size, top + o.map_size};
  canvas.frame(map, palette::kInk);
  // Range rings every quarter of the map's half width (a nice length), labelled on white.
  const double cx = left + o.map_size / 2.0, cy = top + o.map_size / 2.0;
  const double ring_step = niceAbove(reach / 4.0 - 1e-9);
  TextStyle small;
  small.size = 10;
  small.color = kRing;
  for (double r = ring_step; r < reach * 1.42; r += ring_step) {
    const double rp = r * px_per_m;
    for (int k = 0; k < 360; k += 2) {  // dashed
      const double a0 = k * M_PI / 180.0, a1 = (k + 1) * M_PI / 180.0;
      const double x0 = cx + rp * std::cos(a0), y0 = cy + rp * std::sin(a0),
                   x1 = cx + rp * std::cos(a1), y1 = cy + rp * std::sin(a1);
      if (x0 >= map.x0 && x0 < map.x1 && y0 >= map.y0 && y0 < map.y1)
        canvas.line(x0, y0, x1, y1, kRing);
    }
    if (cy - rp > map.y0 + 8) {
      char label[32];
      std::snprintf(label, sizeof(label), "%g m", r);
      const Rect box = canvas.measure(label, small);
      const int tx = static_cast<int>(cx) + 4, ty = static_cast<int>(cy - rp) + 2;
      canvas.fill({tx - 1, ty, tx + box.width() + 2, ty + box.height() + 1}, Rgb{255, 255, 255},
                  0.85);
      canvas.text(label, tx, ty, small);
    }
  }
  // The sensor: a black arrow head pointing forward (+x, up).
  canvas.triangle(cx, cy - 11, cx - 7, cy + 7, cx + 7, cy + 7, palette::kInk);
  canvas.triangle(cx, cy - 6, cx - 3.5, cy + 3.5, cx + 3.5, cy + 3.5, Rgb{255, 255, 255});
  TextStyle title;
  title.size = 15;
  title.bold = true;
  canvas.text(o.title, left, 8, title);
  TextStyle sub;
  sub.size = 12;
  canvas.text(o.subtitle, left, 30, sub);
  // Legend.
  int y = top + 4;
  const int lx = map.x1 + 18;
  TextStyle head;
  head.size = 12;
  head.bold = true;
  canvas.text("cells", lx, y, head);
  y += 22;
  GroundCell sample;
  sample.points = 1;
  for (const auto& [cls, name] : {std::pair{GroundCellClass::Floor, "floor"},
                                  {GroundCellClass::Ramp, "ramp"},
                                  {GroundCellClass::Step, "step (curb)"},
                                  {GroundCellClass::Obstacle, "obstacle"},
                                  {GroundCellClass::Unknown, "unknown (few points)"}}) {
    sample.cell_class = cls;
    sample.passable = cls != GroundCellClass::Obstacle && cls != GroundCellClass::Unknown;
    y = drawSwatch(canvas, lx, y, traversabilityColour(sample), name);
  }
  y += 8;
  sample.cell_class = GroundCellClass::Step;
  sample.passable = false;
  y = drawSwatch(canvas, lx, y, traversabilityColour(sample), "darker: not passable");
  y = drawSwatch(canvas, lx, y, kEmpty, "no points");
  y += 14;
  canvas.triangle(lx + 8, y, lx + 1, y + 16, lx + 15, y + 16, palette::kInk);
  canvas.text("sensor, facing +x (up)", lx + 22, y + 2, sub);
  y += 30;
  // Scale bar: one ring step.
  const int bar_px = static_cast<int>(std::lround(ring_step * px_per_m));
  canvas.fill({lx, y, lx + bar_px, y + 5}, palette::kInk);
  char bar_label[32];
  std::snprintf(bar_label, sizeof(bar_label), "%g m", ring_step);
  canvas.text(bar_label, lx + bar_px + 6, y - 3, sub);
  y += 24;
  canvas.text("dashed rings: range", lx, y, sub);
  char width[64];
  std::snprintf(width, sizeof(width), "map: %g m wide, robot frame", 2 * reach);
  canvas.text(width, lx, y + 18, sub);
  return canvas;
}

}  // namespace pcl_terrain::viz
