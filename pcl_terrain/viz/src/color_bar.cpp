#include <pcl_terrain/viz/color_bar.h>

#include <pcl_terrain/viz/axis_ticks.h>
#include <pcl_terrain/viz/palette.h>

#include <algorithm>
#include <cmath>

namespace pcl_terrain::viz {

void drawColorBar(Canvas& c, const Rect& bar, double lo, double hi,
                  const std::function<Rgb(double)>& colour, const std::string& label) {
  for (int y = bar.y0; y < bar.y1; ++y) {
    const double v = lo + (hi - lo) * (bar.y1 - 1 - y) / std::max(1, bar.height() - 1);
    c.fill({bar.x0, y, bar.x1, y + 1}, colour(v));
  }
  c.frame(bar, palette::kInk);
  TextStyle tick;
  tick.size = 10;
  // A span of at least one unit, so an empty range (e.g. 0 hits) still gets a readable axis.
  const double span = std::max(1.0, hi - lo);
  const std::vector<double> ticks = niceTicks(lo, lo + span, std::max(2, bar.height() / 40));
  const double step = ticks.size() > 1 ? ticks[1] - ticks[0] : 1.0;
  for (double v : ticks) {
    if (v > hi || v < lo) continue;
    const int y = bar.y1 - 1 - static_cast<int>(std::lround((v - lo) / span * (bar.height() - 1)));
    c.line(bar.x1, y, bar.x1 + 4, y, palette::kInk);
    c.text(formatTick(v, step), bar.x1 + 6, y, tick, HAlign::Left, VAlign::Center);
  }
  TextStyle text;
  text.size = 11;
  c.text(label, bar.x0, bar.y1 + 6, text);
}

int drawSwatch(Canvas& c, int x, int y, Rgb colour, const std::string& label) {
  const Rect r{x, y, x + 16, y + 14};
  c.fill(r, colour);
  c.frame(r, palette::kInk);
  TextStyle text;
  text.size = 11;
  c.text(label, r.x1 + 6, r.cy(), text, HAlign::Left, VAlign::Center);
  return y + 22;
}

}  // namespace pcl_terrain::viz
