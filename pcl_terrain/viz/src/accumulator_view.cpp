// (c) The grid Radon accumulator as seed 003 Fig. 5 draws it: one 15 x 15 slice per theta.
#include <pcl_terrain/viz/stepfield_views.h>

#include <pcl_terrain/viz/color_bar.h>
#include <pcl_terrain/viz/decision_overlay.h>
#include <pcl_terrain/viz/palette.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace pcl_terrain::viz {
namespace {
constexpr int kLeft = 20, kRight = 210, kBottom = 48, kTopGap = 12;
constexpr int kGap = 6;        // between slices [px]
constexpr int kLabelSize = 9;  // theta label [px]
constexpr int kLabelH = 12;    // row of the theta label above a slice [px]

std::string thetaLabel(double rad, double step_rad) {
  const double deg = rad * 180.0 / M_PI;
  char buf[32];
  // Whole degrees when the step is whole, else one decimal.
  const double step_deg = step_rad * 180.0 / M_PI;
  std::snprintf(buf, sizeof buf, std::abs(step_deg - std::round(step_deg)) < 1e-9 ? "%.0f" : "%.1f",
                deg);
  return buf;
}
}  // namespace

Rect AccumulatorLayout::slice(int it) const {
  const int x = plot.x0 + (it % slice_cols) * pitch_x,
            y = plot.y0 + (it / slice_cols) * pitch_y + label_h;
  return {x, y, x + offsets * entry_px, y + offsets * entry_px};
}

Rect AccumulatorLayout::entry(int it, int ix, int iy) const {
  const Rect s = slice(it);
  return {s.x0 + iy * entry_px, s.y0 + ix * entry_px, s.x0 + (iy + 1) * entry_px,
          s.y0 + (ix + 1) * entry_px};
}

AccumulatorLayout accumulatorLayout(const GridRadonTransform& t, const ViewSettings& o) {
  AccumulatorLayout L;
  L.offsets = t.numOffsets();
  L.label_h = kLabelH;
  const int n = t.numTheta(), k = L.offsets;
  const int top = headerHeight(o) + kTopGap;
  const int w = o.width - kLeft - kRight, h = o.height - top - kBottom;
  // Try every number of slices per row; keep the one giving the largest entries.
  int best_p = 0, best_c = 1;
  for (int c = 1; c <= n; ++c) {
    const int r = (n + c - 1) / c;
    const int p =
        std::min((w - (c - 1) * kGap) / (c * k), (h - r * kLabelH - (r - 1) * kGap) / (r * k));
    if (p > best_p) best_p = p, best_c = c;
  }
  if (best_p < 1)
    throw std::invalid_argument("accumulator view: image too small for one pixel per entry");
  L.entry_px = best_p;
  L.slice_cols = best_c;
  L.slice_rows = (n + best_c - 1) / best_c;
  L.pitch_x = k * best_p + kGap;
  L.pitch_y = kLabelH + k * best_p + kGap;
  L.plot = {kLeft, top, kLeft + L.slice_cols * L.pitch_x - kGap,
            top + L.slice_rows * L.pitch_y - kGap};
  const int bx = L.plot.x1 + 24;
  L.legend = {bx, L.plot.y0 + 8, bx + 16,
              L.plot.y0 + 8 + std::clamp(L.plot.height() - 120, 80, 300)};
  return L;
}

Canvas renderAccumulator(const GridRadonTransform& t, const ViewSettings& o) {
  const AccumulatorLayout L = accumulatorLayout(t, o);
  Canvas c(o.width, o.height, palette::kBackground);
  const GridRadonPeak peak = t.peak();
  const double max_votes = peak.valid() ? peak.votes : 0.0;
  const int k = L.offsets;
  TextStyle label;
  label.size = kLabelSize;
  for (int it = 0; it < t.numTheta(); ++it) {
    const Rect s = L.slice(it);
    for (int ix = 0; ix < k; ++ix)
      for (int iy = 0; iy < k; ++iy)
        c.fill(L.entry(it, ix, iy), palette::binGrey(t.count(it, ix, iy), max_votes));
    c.text(thetaLabel(t.theta(it), t.numTheta() > 1 ? t.theta(1) : M_PI / 2), s.x0, s.y0 - 1, label,
           HAlign::Left, VAlign::Bottom);
  }
  if (peak.valid()) {
    // Slice frame first: where the entry sits on the slice border its frame must win.
    c.frame(L.slice(peak.theta_index), palette::kWinnerSlice, 2);
    c.frame(L.entry(peak.theta_index, peak.x_index, peak.y_index), palette::kWinnerCell, 1);
  }
  drawColorBar(
      c, L.legend, 0.0, max_votes, [max_votes](double v) { return palette::binGrey(v, max_votes); },
      "votes");
  int y = L.legend.y1 + 30;
  char buf[160];
  std::snprintf(
      buf, sizeof buf, "winning slice (%s deg)",
      peak.valid()
          ? thetaLabel(t.theta(peak.theta_index), t.numTheta() > 1 ? t.theta(1) : M_PI / 2).c_str()
          : "-");
  y = drawSwatch(c, L.legend.x0, y, palette::kWinnerSlice, buf);
  drawSwatch(c, L.legend.x0, y, palette::kWinnerCell, "winning entry (max)");
  TextStyle caption;
  caption.size = 12;
  std::snprintf(buf, sizeof buf,
                "theta [deg] above each slice; inside: X_grid downward, Y_grid to the right, %.0f "
                "mm per entry",
                t.step() * 1000.0);
  c.text(buf, L.plot.x0, L.plot.y1 + 12, caption);
  char sub[256];
  if (peak.valid())
    std::snprintf(
        sub, sizeof sub,
        "max at theta %s deg, X %d, Y %d (offsets %.0f, %.0f mm): %u votes; %d slices of %d x %d, "
        "%zu edge cells",
        thetaLabel(t.theta(peak.theta_index), t.numTheta() > 1 ? t.theta(1) : M_PI / 2).c_str(),
        peak.x_index, peak.y_index, (peak.x_index + 0.5) * t.step() * 1000.0,
        (peak.y_index + 0.5) * t.step() * 1000.0, static_cast<unsigned>(peak.votes), t.numTheta(),
        k, k, t.points().size());
  else
    std::snprintf(sub, sizeof sub, "empty accumulator: no edge cell voted (%d slices of %d x %d)",
                  t.numTheta(), k, k);
  drawHeader(c, o, "Grid Radon accumulator", sub);
  return c;
}

}  // namespace pcl_terrain::viz
