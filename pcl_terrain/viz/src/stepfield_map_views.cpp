// (a) heightfield, (b) masked Sobel edges, (d) block model: top views sharing GridMapLayout.
#include <pcl_terrain/viz/stepfield_views.h>

#include <pcl_terrain/viz/axis_ticks.h>
#include <pcl_terrain/viz/color_bar.h>
#include <pcl_terrain/viz/decision_overlay.h>
#include <pcl_terrain/viz/palette.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <set>
#include <stdexcept>

namespace pcl_terrain::viz {
namespace {

// Ticks in metres under and left of the map, axis titles naming the robot-frame directions.
void drawMetricAxes(Canvas& c, const GridMapLayout& L) {
  c.frame(L.plot, palette::kInk);
  TextStyle tick;
  tick.size = 11;
  const double x1 = L.origin_x + L.cols * L.resolution, y1 = L.origin_y + L.rows * L.resolution;
  const std::vector<double> xt = niceTicks(L.origin_x, x1, std::max(2, L.plot.width() / 80));
  const double xs = xt.size() > 1 ? xt[1] - xt[0] : 1.0;
  for (double x : xt) {
    if (x < L.origin_x || x > x1) continue;
    const int px = static_cast<int>(std::lround(L.toPixel(x, L.origin_y).x()));
    c.line(px, L.plot.y1 + 1, px, L.plot.y1 + 6, palette::kInk);
    c.text(formatTick(x, xs), px, L.plot.y1 + 8, tick, HAlign::Center);
  }
  const std::vector<double> yt = niceTicks(L.origin_y, y1, std::max(2, L.plot.height() / 50));
  const double ys = yt.size() > 1 ? yt[1] - yt[0] : 1.0;
  for (double y : yt) {
    if (y < L.origin_y || y > y1) continue;
    const int py = static_cast<int>(std::lround(L.toPixel(L.origin_x, y).y()));
    c.line(L.plot.x0 - 6, py, L.plot.x0 - 1, py, palette::kInk);
    c.text(formatTick(y, ys), L.plot.x0 - 9, py, tick, HAlign::Right, VAlign::Center);
  }
  TextStyle title;
  title.size = 12;
  c.text("x [m] (forward)", L.plot.cx(), L.plot.y1 + 28, title, HAlign::Center);
  title.angle_deg = 90;
  c.text("y [m] (left)", 8, L.plot.cy(), title, HAlign::Left, VAlign::Center);
}

// Whole pixels per cell: one colour per cell, filled as a square (30x fewer colour look-ups at
// 5 px per cell). Otherwise one pass over the pixels, so fields with more cells than pixels draw.
void paintCells(Canvas& c, const GridMapLayout& L, const std::function<Rgb(std::size_t)>& colour) {
  if (L.px_per_cell >= 1.0) {
    for (int iy = 0; iy < L.rows; ++iy)
      for (int ix = 0; ix < L.cols; ++ix)
        c.fill(L.cell(ix, iy), colour(static_cast<std::size_t>(iy) * L.cols + ix));
    return;
  }
  const double s = L.px_per_cell;
  for (int y = L.plot.y0; y < L.plot.y1; ++y) {
    const int iy = L.rows - 1 - std::min(L.rows - 1, static_cast<int>((y - L.plot.y0) / s));
    for (int x = L.plot.x0; x < L.plot.x1; ++x) {
      const int ix = std::min(L.cols - 1, static_cast<int>((x - L.plot.x0) / s));
      c.set(x, y, colour(static_cast<std::size_t>(iy) * L.cols + ix));
    }
  }
}

std::string mm(double metres) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.0f mm", metres * 1000.0);
  return buf;
}

// Convex quad p[0..3] filled at pixel centres, clipped to clip: blocks at the border of the field
// reach past it and must not paint over the axes.
void fillQuad(Canvas& c, const Eigen::Vector2d (&p)[4], Rgb colour, const Rect& clip) {
  double x0 = p[0].x(), x1 = x0, y0 = p[0].y(), y1 = y0;
  for (const auto& q : p)
    x0 = std::min(x0, q.x()), x1 = std::max(x1, q.x()), y0 = std::min(y0, q.y()),
    y1 = std::max(y1, q.y());
  const int xa = std::max(clip.x0, int(std::floor(x0))),
            xb = std::min(clip.x1 - 1, int(std::ceil(x1)));
  const int ya = std::max(clip.y0, int(std::floor(y0))),
            yb = std::min(clip.y1 - 1, int(std::ceil(y1)));
  for (int y = ya; y <= yb; ++y)
    for (int x = xa; x <= xb; ++x) {
      int pos = 0, neg = 0;
      for (int k = 0; k < 4; ++k) {
        const Eigen::Vector2d& a = p[k];
        const Eigen::Vector2d& b = p[(k + 1) % 4];
        const double e = (b.x() - a.x()) * (y - a.y()) - (b.y() - a.y()) * (x - a.x());
        pos += e >= 0;
        neg += e <= 0;
      }
      if (pos == 4 || neg == 4) c.set(x, y, colour);
    }
}

const char* statisticName(CellStatistic s) {
  return s == CellStatistic::Max        ? "max"
         : s == CellStatistic::Min      ? "min"
         : s == CellStatistic::MidRange ? "mid-range"
                                        : "mean";
}

}  // namespace

Canvas renderHeightfield(const Heightfield& f, const ViewSettings& o, CellStatistic stat) {
  const GridMapLayout L = gridMapLayout(f, o);
  Canvas c(o.width, o.height, palette::kBackground);
  const std::vector<float>& h = f.heights(stat);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (std::size_t i = 0; i < h.size(); ++i)
    if (f.observed(i)) lo = std::min(lo, double(h[i])), hi = std::max(hi, double(h[i]));
  if (!(lo <= hi)) lo = hi = 0.0;
  // Legend in mm; at least 1 mm of range so a flat field is one colour, not a division by zero.
  const double lo_mm = lo * 1000.0, hi_mm = std::max(hi * 1000.0, lo * 1000.0 + 1.0);
  const auto ramp = [&](double v_mm) {
    return palette::heightRamp((v_mm - lo_mm) / (hi_mm - lo_mm));
  };
  paintCells(c, L, [&](std::size_t i) {
    return f.observed(i) ? ramp(h[i] * 1000.0) : palette::kUnobserved;
  });
  drawMetricAxes(c, L);
  drawColorBar(c, L.legend, lo_mm, hi_mm, ramp, "height [mm]");
  const std::size_t unobserved = f.size() - f.numObserved();
  drawSwatch(c, L.legend.x0, L.legend.y1 + 30, palette::kUnobserved,
             "unobserved (" + std::to_string(unobserved) + ")");
  char sub[256];
  std::snprintf(
      sub, sizeof sub,
      "%s height per cell; %d x %d cells of %.0f mm, %zu observed (%.0f %%); %.0f .. %.0f mm",
      statisticName(stat), f.cols(), f.rows(), f.getResolution() * 1000.0, f.numObserved(),
      100.0 * f.numObserved() / f.size(), lo * 1000.0, hi * 1000.0);
  drawHeader(c, o, "Heightfield", sub);
  return c;
}

Canvas renderEdges(const Heightfield& f, const EdgeImage& e, double threshold,
                   const ViewSettings& o) {
  const GridMapLayout L = gridMapLayout(f, o);
  if (e.cols != f.cols() || e.rows != f.rows() || e.strength.size() != f.size() ||
      e.edge.size() != f.size())
    throw std::invalid_argument("edge view: edge image and heightfield differ in size");
  Canvas c(o.width, o.height, palette::kBackground);
  const double t_mm = threshold * 1000.0;
  // The histogram's convention: below the threshold one grey scale, at or above it white.
  paintCells(c, L, [&](std::size_t i) {
    if (!f.observed(i)) return palette::kUnobserved;
    return e.edge[i] ? palette::kPeak : palette::binGrey(e.strength[i] * 1000.0, t_mm);
  });
  drawMetricAxes(c, L);
  drawColorBar(
      c, L.legend, 0.0, t_mm, [t_mm](double v) { return palette::binGrey(v, t_mm); },
      "strength [mm]");
  int y = L.legend.y1 + 30;
  y = drawSwatch(c, L.legend.x0, y, palette::kPeak,
                 ">= " + mm(threshold) + " edge (" + std::to_string(e.edge_cells.size()) + ")");
  drawSwatch(c, L.legend.x0, y, palette::kUnobserved, "unobserved (never an edge)");
  char sub[256];
  std::snprintf(sub, sizeof sub,
                "%zu edge cells of %zu observed; strength = |Sobel| / 4 (a clean step of h gives "
                "h); threshold %.0f mm",
                e.edge_cells.size(), f.numObserved(), t_mm);
  drawHeader(c, o, "Masked Sobel edges", sub);
  return c;
}

namespace {

// The blocks as rotated squares coloured by their nearest level; returns the count per level.
std::vector<std::size_t> drawBlocks(Canvas& c, const GridMapLayout& L,
                                    const std::vector<Block>& blocks, const HeightLevels& levels,
                                    std::set<int>& grids) {
  const int n = static_cast<int>(levels.levels().size());
  std::vector<std::size_t> per_level(n, 0);
  const double px_per_m = L.px_per_cell / L.resolution;
  for (const Block& b : blocks) {
    const int li = levels.classify(b.height);
    if (li < 0) continue;
    ++per_level[li];
    grids.insert(b.grid);
    const Eigen::Vector2d m = L.toPixel(b.centre.x(), b.centre.y());
    // Half side one pixel short, so neighbouring blocks keep a gap and stay countable.
    const double r = std::max(0.5, b.cell * px_per_m / 2.0 - 1.0);
    // Grid axes in pixels: image y points down, so world +y flips.
    const Eigen::Vector2d u(std::cos(b.theta), -std::sin(b.theta)),
        v(-std::sin(b.theta), -std::cos(b.theta));
    const Eigen::Vector2d corners[4] = {m + r * (-u - v), m + r * (u - v), m + r * (u + v),
                                        m + r * (-u + v)};
    fillQuad(c, corners, palette::levelColour(li, n), L.plot);
  }
  return per_level;
}

// The level legend with the block counts, highest on top like the colour bars; returns the next y.
int drawLevelLegend(Canvas& c, const GridMapLayout& L, const HeightLevels& levels,
                    const std::vector<std::size_t>& per_level) {
  TextStyle head;
  head.size = 11;
  head.bold = true;
  c.text("level: blocks", L.legend.x0, L.legend.y0, head);
  const int n = static_cast<int>(levels.levels().size());
  int y = L.legend.y0 + 22;
  for (int i = n - 1; i >= 0; --i)
    y = drawSwatch(c, L.legend.x0, y, palette::levelColour(i, n),
                   mm(levels.levels()[i]) + ": " + std::to_string(per_level[i]));
  return y;
}

}  // namespace

Canvas renderBlocks(const Heightfield& f, const std::vector<Block>& blocks,
                    const HeightLevels& levels, const ViewSettings& o) {
  const GridMapLayout L = gridMapLayout(f, o);
  Canvas c(o.width, o.height, palette::kBackground);
  // Observed cells as a faint backdrop: where the sensor saw, and so where blocks could be.
  paintCells(c, L, [&](std::size_t i) {
    return f.observed(i) ? palette::kObserved : palette::kBackground;
  });
  std::set<int> grids;
  const std::vector<std::size_t> per_level = drawBlocks(c, L, blocks, levels, grids);
  drawMetricAxes(c, L);
  const int y = drawLevelLegend(c, L, levels, per_level);
  drawSwatch(c, L.legend.x0, y + 8, palette::kObserved, "observed cells");
  char sub[256];
  std::snprintf(
      sub, sizeof sub,
      "%zu blocks on %zu grid%s, each a %s square at its grid's theta, coloured by nearest level",
      blocks.size(), grids.size(), grids.size() == 1 ? "" : "s",
      blocks.empty() ? "-" : mm(blocks.front().cell).c_str());
  drawHeader(c, o, "Block model (top view)", sub);
  return c;
}

Canvas renderBlockMap(const std::vector<Block>& blocks, const HeightLevels& levels,
                      const std::vector<Eigen::Vector3d>& path, const ViewSettings& o) {
  // The extent of the blocks and the path, a block's side around them, on a tenth-of-a-block grid.
  double x0 = 0, x1 = 0, y0 = 0, y1 = 0, cell = 0.09;
  bool any = false;
  const auto extend = [&](double x, double y, double r) {
    if (!any) x0 = x1 = x, y0 = y1 = y, any = true;
    x0 = std::min(x0, x - r), x1 = std::max(x1, x + r), y0 = std::min(y0, y - r),
    y1 = std::max(y1, y + r);
  };
  for (const Block& b : blocks) {
    cell = b.cell;
    extend(b.centre.x(), b.centre.y(), b.cell);
  }
  for (const Eigen::Vector3d& p : path) extend(p.x(), p.y(), cell);
  if (!any) extend(0.0, 0.0, cell);
  const double res = cell / 10.0;
  const GridMapLayout L = gridMapLayout(x0, y0, static_cast<int>(std::ceil((x1 - x0) / res)),
                                        static_cast<int>(std::ceil((y1 - y0) / res)), res, o);
  Canvas c(o.width, o.height, palette::kBackground);
  std::set<int> grids;
  const std::vector<std::size_t> per_level = drawBlocks(c, L, blocks, levels, grids);
  // The path: one segment per motion, a dot per frame, the last pose as an arrow along its heading.
  for (std::size_t i = 0; i < path.size(); ++i) {
    const Eigen::Vector2d p = L.toPixel(path[i].x(), path[i].y());
    if (i > 0) {
      const Eigen::Vector2d q = L.toPixel(path[i - 1].x(), path[i - 1].y());
      c.line(q.x(), q.y(), p.x(), p.y(), palette::kPath, 2);
    }
    c.fill({static_cast<int>(p.x()) - 2, static_cast<int>(p.y()) - 2, static_cast<int>(p.x()) + 3,
            static_cast<int>(p.y()) + 3},
           palette::kPath);
  }
  if (!path.empty()) {
    const Eigen::Vector3d& last = path.back();
    const Eigen::Vector2d p = L.toPixel(last.x(), last.y());
    const Eigen::Vector2d f(std::cos(last.z()), -std::sin(last.z())), s(-f.y(), f.x());
    const double a = 14.0;
    c.triangle(p.x() + a * f.x(), p.y() + a * f.y(), p.x() - 0.5 * a * f.x() + 0.5 * a * s.x(),
               p.y() - 0.5 * a * f.y() + 0.5 * a * s.y(), p.x() - 0.5 * a * f.x() - 0.5 * a * s.x(),
               p.y() - 0.5 * a * f.y() - 0.5 * a * s.y(), palette::kPath);
  }
  drawMetricAxes(c, L);
  const int y = drawLevelLegend(c, L, levels, per_level);
  drawSwatch(c, L.legend.x0, y + 8, palette::kPath,
             "robot path (" + std::to_string(path.size()) + " frames)");
  char sub[256];
  std::snprintf(
      sub, sizeof sub,
      "%zu blocks in the map frame (the first frame's robot frame), coloured by nearest level",
      blocks.size());
  drawHeader(c, o, "Block map and path (top view)", sub);
  return c;
}

}  // namespace pcl_terrain::viz
