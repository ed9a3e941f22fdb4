#include <pcl_terrain/viz/cloud_view.h>

#include <pcl_terrain/viz/axis_ticks.h>
#include <pcl_terrain/viz/decision_overlay.h>
#include <pcl_terrain/viz/palette.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <vector>

namespace pcl_terrain::viz {
namespace {

constexpr int kLeft = 64, kRight = 170, kBottom = 56, kTopGap = 12;
constexpr Rgb kSky{45, 45, 55};
constexpr Rgb kOther{150, 165, 200};

struct Projected {
  float az, el, range;
  bool plane;
};

Rgb shade(Rgb c, double f) {
  return {static_cast<std::uint8_t>(c.r * f), static_cast<std::uint8_t>(c.g * f),
          static_cast<std::uint8_t>(c.b * f)};
}

double brightness(float range, float r0, float r1) {
  // Near points bright, far ones dim, but never below 45 % so colours stay recognisable.
  return r1 > r0 ? 1.0 - 0.55 * (range - r0) / (r1 - r0) : 1.0;
}

}  // namespace

Canvas renderCloudView(const pcl::PointCloud<pcl::PointXYZL>& cloud, const ViewSettings& o,
                       bool passable, CloudViewLayout* out_layout) {
  const int top = headerHeight(o) + kTopGap;
  const int w = o.width - kLeft - kRight, h = o.height - top - kBottom;
  if (w < 40 || h < 40)
    throw std::invalid_argument("cloud view: image too small (needs about 300x200 px)");
  std::vector<Projected> pts;
  pts.reserve(cloud.size());
  std::size_t on_plane = 0;
  for (const auto& p : cloud) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z) || p.x <= 0.05f) continue;
    const float az = std::atan2(p.y, p.x) * 180.f / static_cast<float>(M_PI);
    const float el = std::atan2(p.z, std::hypot(p.x, p.y)) * 180.f / static_cast<float>(M_PI);
    pts.push_back({az, el, std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z), p.label == kLabelPlane});
    on_plane += p.label == kLabelPlane;
  }
  float az0 = -25, az1 = 25, el0 = -20, el1 = 20, r0 = 0, r1 = 1;  // an SR-3000 field when empty
  if (!pts.empty()) {
    az0 = el0 = r0 = std::numeric_limits<float>::max();
    az1 = el1 = r1 = std::numeric_limits<float>::lowest();
    for (const Projected& q : pts) {
      az0 = std::min(az0, q.az), az1 = std::max(az1, q.az);
      el0 = std::min(el0, q.el), el1 = std::max(el1, q.el);
      r0 = std::min(r0, q.range), r1 = std::max(r1, q.range);
    }
  }
  const double pad = 1.0;  // [deg] so edge points are not cut by the frame
  const double span_az = std::max(1.0, az1 - az0 + 2 * pad),
               span_el = std::max(1.0, el1 - el0 + 2 * pad);
  CloudViewLayout L;
  L.px_per_deg = std::min(w / span_az, h / span_el);
  const int pw = static_cast<int>(span_az * L.px_per_deg),
            ph = static_cast<int>(span_el * L.px_per_deg);
  L.plot = {kLeft + (w - pw) / 2, top + (h - ph) / 2, kLeft + (w - pw) / 2 + pw,
            top + (h - ph) / 2 + ph};
  L.az_max = az1 + pad;
  L.el_max = el1 + pad;

  Canvas c(o.width, o.height, palette::kBackground);
  c.fill(L.plot, kSky);
  // Splat size from the density, so a sparse cloud still reads as surfaces.
  const double per_point = pts.empty() ? 1.0 : static_cast<double>(pw) * ph / pts.size();
  // Rounded up: a regular sensor grid projected at a non-integer scale leaves one-pixel seams
  // otherwise.
  const int radius = std::clamp(static_cast<int>(std::ceil(0.5 * std::sqrt(per_point))), 1, 6);
  std::vector<float> depth(static_cast<std::size_t>(pw) * ph,
                           std::numeric_limits<float>::infinity());
  const Rgb plane_colour = passable ? palette::kPlane : palette::kBlockedPlane;
  for (const Projected& q : pts) {
    const int u = static_cast<int>((L.az_max - q.az) * L.px_per_deg);
    const int v = static_cast<int>((L.el_max - q.el) * L.px_per_deg);
    const Rgb col = shade(q.plane ? plane_colour : kOther, brightness(q.range, r0, r1));
    for (int dv = -radius; dv <= radius; ++dv)
      for (int du = -radius; du <= radius; ++du) {
        const int x = u + du, y = v + dv;
        if (x < 0 || y < 0 || x >= pw || y >= ph) continue;
        float& z = depth[static_cast<std::size_t>(y) * pw + x];
        if (q.range < z) {
          z = q.range;
          c.set(L.plot.x0 + x, L.plot.y0 + y, col);
        }
      }
  }
  c.frame(L.plot, palette::kInk);
  // Axes in degrees: azimuth positive to the left (REP-103 y left), elevation up.
  TextStyle tick;
  tick.size = 11;
  const std::vector<double> ta =
      niceTicks(L.az_max - pw / L.px_per_deg, L.az_max, std::max(2, pw / 70));
  const double sa = ta.size() > 1 ? ta[1] - ta[0] : 1.0;
  for (double a : ta) {
    const int x = L.plot.x0 + static_cast<int>(std::lround((L.az_max - a) * L.px_per_deg));
    c.line(x, L.plot.y1, x, L.plot.y1 + 5, palette::kInk);
    c.text(formatTick(a, sa), x, L.plot.y1 + 7, tick, HAlign::Center);
  }
  const std::vector<double> te =
      niceTicks(L.el_max - ph / L.px_per_deg, L.el_max, std::max(2, ph / 50));
  const double se = te.size() > 1 ? te[1] - te[0] : 1.0;
  for (double e : te) {
    const int y = L.plot.y0 + static_cast<int>(std::lround((L.el_max - e) * L.px_per_deg));
    c.line(L.plot.x0 - 6, y, L.plot.x0 - 1, y, palette::kInk);
    c.text(formatTick(e, se), L.plot.x0 - 9, y, tick, HAlign::Right, VAlign::Center);
  }
  TextStyle axis;
  axis.size = 12;
  c.text("azimuth [deg], left positive (sensor frame)", L.plot.cx(), L.plot.y1 + 26, axis,
         HAlign::Center);
  axis.angle_deg = 90;
  c.text("elevation [deg]", 8, L.plot.cy(), axis, HAlign::Left, VAlign::Center);
  // Legend: the two labels, then range brightness.
  TextStyle lab;
  lab.size = 11;
  const int lx = o.width - kRight + 14;
  int ly = L.plot.y0;
  char buf[96];
  c.fill({lx, ly, lx + 14, ly + 12}, plane_colour);
  c.text(passable ? "drivable plane (" + std::to_string(on_plane) + ")"
                  : std::string("winning plane,"),
         lx + 20, ly + 6, lab, HAlign::Left, VAlign::Center);
  if (!passable)
    c.text("not passable (" + std::to_string(on_plane) + ")", lx + 20, ly + 20, lab, HAlign::Left,
           VAlign::Center);
  ly += passable ? 22 : 36;
  c.fill({lx, ly, lx + 14, ly + 12}, kOther);
  c.text("rest (" + std::to_string(pts.size() - on_plane) + ")", lx + 20, ly + 6, lab, HAlign::Left,
         VAlign::Center);
  ly += 30;
  const int bar_h = 100;
  for (int i = 0; i < bar_h; ++i) {
    const float range = r0 + (r1 - r0) * i / (bar_h - 1.f);
    c.fill({lx, ly + i, lx + 14, ly + i + 1}, shade(kOther, brightness(range, r0, r1)));
  }
  c.frame({lx, ly, lx + 14, ly + bar_h}, palette::kInk);
  std::snprintf(buf, sizeof buf, "%.1f m", r0);
  c.text(pts.empty() ? "-" : buf, lx + 20, ly, lab, HAlign::Left, VAlign::Center);
  std::snprintf(buf, sizeof buf, "%.1f m", r1);
  c.text(pts.empty() ? "-" : buf, lx + 20, ly + bar_h, lab, HAlign::Left, VAlign::Center);
  c.text("range", lx, ly + bar_h + 12, lab);
  std::snprintf(buf, sizeof buf,
                "%zu points in front of the sensor, %zu on the plane; camera at the sensor",
                pts.size(), on_plane);
  drawHeader(c, o, "Cloud by label", buf);
  if (out_layout) *out_layout = L;
  return c;
}

}  // namespace pcl_terrain::viz
