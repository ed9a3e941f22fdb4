#include <pcl_terrain/viz/decision_overlay.h>
#include <pcl_terrain/viz/palette.h>

#include <algorithm>
#include <cstdio>

namespace pcl_terrain::viz {
namespace {

constexpr int kTitleSize = 16, kSubtitleSize = 12, kOverlaySize = 12, kPad = 8;

std::string fmt(const char* f, double a, double b) {
  char buf[128];
  std::snprintf(buf, sizeof buf, f, a, b);
  return buf;
}

TextStyle overlayStyle(bool holds) {
  TextStyle s;
  s.size = kOverlaySize;
  s.mono = true;
  s.bold = true;
  s.color = holds ? palette::kPass : palette::kFail;
  return s;
}

}  // namespace

std::vector<OverlayLine> overlayLines(const DecisionSummary& d) {
  std::vector<OverlayLine> lines;
  if (d.status != Status::Ok) {
    lines.push_back({std::string("status: ") + toString(d.status) + " (no class)", false});
  } else {
    lines.push_back(
        {"class: " + d.terrain_class + "   passable: " + (d.passable ? "yes" : "no"), d.passable});
  }
  const bool floor_ok = d.floor_fraction > d.t_h;
  lines.push_back({fmt("floor hits/#PC %.3f ", d.floor_fraction, 0) + (floor_ok ? "> " : "<=") +
                       fmt(" t_h %.3f", d.t_h, 0),
                   floor_ok});
  const bool peaks_ok = static_cast<double>(d.peak_bins) < d.t_n;
  lines.push_back({fmt("peak bins      %5.0f ", static_cast<double>(d.peak_bins), 0) +
                       (peaks_ok ? "< " : ">=") + fmt(" t_n %.0f", d.t_n, 0),
                   peaks_ok});
  const bool max_ok = d.max_fraction > d.t_p;
  lines.push_back({fmt("max hits/#PC   %.3f ", d.max_fraction, 0) + (max_ok ? "> " : "<=") +
                       fmt(" t_p %.3f", d.t_p, 0),
                   max_ok});
  return lines;
}

int headerHeight(const ViewSettings& o) {
  const int titles = kPad + kTitleSize + 6 + kSubtitleSize + kPad;
  if (!o.decision) return titles;
  const int overlay =
      kPad + static_cast<int>(overlayLines(*o.decision).size()) * (kOverlaySize + 4) + kPad;
  return std::max(titles, overlay);
}

namespace {

// Shrinks the font (down to 8 px), then cuts the text, so that it fits in max_width [px].
void fitText(const Canvas& c, std::string& text, TextStyle& style, int max_width) {
  while (style.size > 8 && c.measure(text, style).width() > max_width) --style.size;
  while (text.size() > 4 && c.measure(text, style).width() > max_width)
    text = text.substr(0, text.size() - 4) + "...";
}

}  // namespace

Rect drawHeader(Canvas& c, const ViewSettings& o, const std::string& view_name,
                const std::string& subtitle) {
  const Rect band{0, 0, c.width(), headerHeight(o)};
  int overlay_width = 0;
  if (o.decision) {
    int y = kPad;
    for (const OverlayLine& l : overlayLines(*o.decision)) {
      overlay_width = std::max(
          overlay_width,
          c.text(l.text, c.width() - kPad, y, overlayStyle(l.holds), HAlign::Right).width());
      y += kOverlaySize + 4;
    }
  }
  // Title and subtitle keep clear of the overlay whatever the image width.
  const int room = c.width() - 3 * kPad - overlay_width;
  TextStyle title;
  title.size = kTitleSize;
  title.bold = true;
  title.color = palette::kInk;
  std::string t = view_name + (o.title.empty() ? "" : " - " + o.title);
  fitText(c, t, title, room);
  c.text(t, kPad, kPad, title);
  TextStyle sub;
  sub.size = kSubtitleSize;
  sub.color = palette::kInk;
  std::string st = subtitle;
  fitText(c, st, sub, room);
  c.text(st, kPad, kPad + kTitleSize + 6, sub);
  return band;
}

}  // namespace pcl_terrain::viz
