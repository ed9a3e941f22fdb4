#include <pcl_terrain/viz/sorted_bins_view.h>

#include <pcl_terrain/viz/axis_ticks.h>
#include <pcl_terrain/viz/decision_overlay.h>
#include <pcl_terrain/viz/palette.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <stdexcept>

namespace pcl_terrain::viz {
namespace {

constexpr int kLeft = 72, kRight = 24, kBottom = 56, kTopGap = 14;
constexpr Rgb kBar{110, 110, 110};
constexpr Rgb kPeakBar{40, 90, 200};  // white would vanish on the page: peaks are blue here

}  // namespace

Rect SortedBinsLayout::bar(int r) const {
  const auto at = [this](int k) {
    return plot.x0 + static_cast<int>((static_cast<long long>(k) * plot.width()) / bars);
  };
  const int x0 = at(r), x1 = at(r + 1);
  const int gap = (x1 - x0) >= 4 ? 1 : 0;  // a one-pixel gap keeps neighbouring equal bars apart
  return {x0 + gap, plot.y0, x1 - gap, plot.y1};
}

int SortedBinsLayout::rowOf(double hits) const {
  if (max_hits <= 0) return plot.y1;
  return plot.y1 - static_cast<int>(std::lround(hits / max_hits * plot.height()));
}

std::vector<std::uint32_t> sortedCounts(const PlaneHoughSpace& space) {
  std::vector<std::uint32_t> v = space.counts();
  std::sort(v.begin(), v.end(), std::greater<>());
  return v;
}

SortedBinsLayout sortedBinsLayout(const PlaneHoughSpace& space, const ViewSettings& o,
                                  int max_bars) {
  SortedBinsLayout L;
  const int top = headerHeight(o) + kTopGap;
  const int w = o.width - kLeft - kRight, h = o.height - top - kBottom;
  if (w < 40 || h < 40)
    throw std::invalid_argument("sorted-bins view: image too small (needs about 200x200 px)");
  // By default show ranks well past t_n (the mark sits in the first fifth of the axis) and past
  // the last peak, so the end of the peaks is visible; at most one bar per 2 px.
  int bars = max_bars;
  if (bars <= 0) {
    const HoughBin m = space.maxBin();
    const int peaks = m.valid() ? static_cast<int>(space.binsAbove(o.thresholds.t_m)) : 0;
    bars = std::max({5 * o.thresholds.t_n, 40, peaks + peaks / 4 + 1});
    bars = std::min(bars, std::max(1, w / 2));
  }
  bars = std::min({bars, static_cast<int>(space.numBins()), w});
  L.bars = std::max(1, bars);
  L.plot = {kLeft, top, kLeft + (w / L.bars) * L.bars, top + h};
  if (L.plot.width() == 0) L.plot.x1 = kLeft + w;
  const HoughBin m = space.maxBin();
  L.max_hits = m.valid() ? space.count(m) : 0.0;
  return L;
}

Canvas renderSortedBins(const PlaneHoughSpace& s, const ViewSettings& o, int max_bars) {
  const SortedBinsLayout L = sortedBinsLayout(s, o, max_bars);
  Canvas c(o.width, o.height, palette::kBackground);
  const std::vector<std::uint32_t> v = sortedCounts(s);
  const double level = o.thresholds.t_m * L.max_hits;
  for (int r = 0; r < L.bars; ++r) {
    Rect b = L.bar(r);
    b.y0 = L.rowOf(v[r]);
    c.fill(b, L.max_hits > 0 && v[r] > level ? kPeakBar : kBar);
  }
  // Value axis.
  TextStyle tick;
  tick.size = 11;
  const std::vector<double> ticks =
      niceTicks(0.0, std::max(1.0, L.max_hits), std::max(2, L.plot.height() / 50));
  const double step = ticks.size() > 1 ? ticks[1] - ticks[0] : 1.0;
  for (double t : ticks) {
    if (t > std::max(1.0, L.max_hits)) continue;
    const int y = L.max_hits > 0 ? L.rowOf(t) : L.plot.y1;
    c.line(L.plot.x0 - 6, y, L.plot.x0 - 1, y, palette::kInk);
    c.text(formatTick(t, step), L.plot.x0 - 9, y, tick, HAlign::Right, VAlign::Center);
  }
  c.line(L.plot.x0 - 1, L.plot.y0, L.plot.x0 - 1, L.plot.y1, palette::kInk);
  c.line(L.plot.x0 - 1, L.plot.y1, L.plot.x1, L.plot.y1, palette::kInk);
  TextStyle title;
  title.size = 12;
  title.angle_deg = 90;
  c.text("hits per bin [count]", 8, L.plot.cy(), title, HAlign::Left, VAlign::Center);
  // Rank axis: 1-based ranks as people count them.
  const std::vector<double> rt = niceTicks(1.0, L.bars, std::max(2, L.plot.width() / 80));
  for (double t : rt) {
    const int r = static_cast<int>(t) - 1;
    if (r < 0 || r >= L.bars) continue;
    const int x = L.bar(r).cx();
    c.line(x, L.plot.y1, x, L.plot.y1 + 5, palette::kInk);
    c.text(std::to_string(r + 1), x, L.plot.y1 + 7, tick, HAlign::Center);
  }
  title.angle_deg = 0;
  char buf[160];
  std::snprintf(buf, sizeof buf, "rank of bin by hits (first %d of %zu bins) [1]", L.bars,
                s.numBins());
  c.text(buf, L.plot.cx(), L.plot.y1 + 26, title, HAlign::Center);
  // The two thresholds of the peakedness test.
  TextStyle mark;
  mark.size = 11;
  mark.bold = true;
  if (L.max_hits > 0) {
    const int y = L.rowOf(level);
    c.line(L.plot.x0, y, L.plot.x1, y, palette::kThreshold, 1, 6);
    std::snprintf(buf, sizeof buf, "t_m * max = %.3g * %.0f = %.1f", o.thresholds.t_m, L.max_hits,
                  level);
    const TextStyle st{11, palette::kThreshold, true};
    const Rect box = c.measure(buf, st);
    // On a light box: the label often sits over the bars.
    c.fill({L.plot.x1 - 8 - box.width(), y - 6 - box.height(), L.plot.x1 - 1, y - 1},
           palette::kBackground, 0.85);
    c.text(buf, L.plot.x1 - 4, y - 3, st, HAlign::Right, VAlign::Bottom);
  }
  if (o.thresholds.t_n >= 1 && o.thresholds.t_n <= L.bars) {
    const int x = L.bar(o.thresholds.t_n - 1).cx();
    c.line(x, L.plot.y0, x, L.plot.y1, palette::kMaxMarker, 2, 4);
    c.text("t_n = " + std::to_string(o.thresholds.t_n), x + 5, L.plot.y0 + 2,
           {11, palette::kMaxMarker, true});
  }
  // Legend of the bar colours, top-right inside the plot where the sorted bars are lowest.
  const std::size_t peaks = L.max_hits > 0 ? s.binsAbove(o.thresholds.t_m) : 0;
  const int lx = L.plot.x1 - 230, ly = L.plot.y0 + 24;
  c.fill({lx - 6, ly - 6, lx + 200, ly + 38}, palette::kBackground, 0.85);
  c.fill({lx, ly, lx + 14, ly + 12}, kPeakBar);
  std::snprintf(buf, sizeof buf, "bins > t_m * max (%zu)", peaks);
  c.text(buf, lx + 20, ly + 6, tick, HAlign::Left, VAlign::Center);
  c.fill({lx, ly + 20, lx + 14, ly + 32}, kBar);
  c.text("other bins", lx + 20, ly + 26, tick, HAlign::Left, VAlign::Center);
  std::snprintf(buf, sizeof buf, "%zu bins above t_m*max: %s t_n = %d", peaks,
                static_cast<int>(peaks) < o.thresholds.t_n ? "fewer than" : "not fewer than",
                o.thresholds.t_n);
  drawHeader(c, o, "Hough bins sorted by hits", buf);
  return c;
}

}  // namespace pcl_terrain::viz
