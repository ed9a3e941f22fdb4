#include <pcl_terrain/stepfield/grid_regions.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace pcl_terrain {

namespace {
// Distance of w in [0, cell) to the nearest multiple of cell.
double lineDistance(double w, double cell) {
  return std::min(w, cell - w);
}
}  // namespace

double supportDistance(const Eigen::Vector2f& p, float direction, const GridPose& g,
                       double tolerance, double angle_tolerance) {
  return supportDistance(p, direction, GridFrame(g), tolerance, angle_tolerance);
}

double supportDistance(const Eigen::Vector2f& p, float direction, const GridFrame& frame,
                       double tolerance, double angle_tolerance) {
  const GridPose& g = frame.pose();
  // Angle between a gradient and an axis, modulo half a turn, in [0, pi/2].
  auto off_axis = [](double a, double axis) {
    const double d = wrapPositive(a - axis, M_PI);
    return std::min(d, M_PI - d);
  };
  const Eigen::Vector2d uv = frame.toGrid(p.cast<double>());
  const double du = lineDistance(wrapPositive(uv.x() - g.offset_x, g.cell), g.cell);
  const double dv = lineDistance(wrapPositive(uv.y() - g.offset_y, g.cell), g.cell);
  const bool check = std::isfinite(direction);
  // A u line (u = const) has its normal along u, at angle theta; a v line along theta + 90 deg.
  const bool on_u = du <= tolerance && (!check || off_axis(direction, g.theta) <= angle_tolerance);
  const bool on_v =
      dv <= tolerance && (!check || off_axis(direction, g.theta + 0.5 * M_PI) <= angle_tolerance);
  if (on_u && on_v) return std::min(du, dv);
  if (on_u) return du;
  if (on_v) return dv;
  return std::numeric_limits<double>::infinity();
}

std::vector<int> supportingPoints(const std::vector<Eigen::Vector2f>& points, const GridPose& g,
                                  double tolerance, const std::vector<float>* directions,
                                  double angle_tolerance) {
  std::vector<int> ids;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const GridFrame frame(g);
  for (std::size_t k = 0; k < points.size(); ++k)
    if (std::isfinite(supportDistance(points[k], directions ? (*directions)[k] : nan, frame,
                                      tolerance, angle_tolerance)))
      ids.push_back(static_cast<int>(k));
  return ids;
}

GridCellCounts borderSupport(const std::vector<Eigen::Vector2f>& points,
                             const std::vector<int>& support, const GridPose& g, double tolerance) {
  GridCellCounts counts;
  const GridFrame frame(g);
  for (int k : support) {
    const Eigen::Vector2d uv = frame.toGrid(points[k].cast<double>());
    const double fu = (uv.x() - g.offset_x) / g.cell, fv = (uv.y() - g.offset_y) / g.cell;
    // Nearest line index on each axis and the cell row/column the point runs along.
    const int lu = static_cast<int>(std::lround(fu)), lv = static_cast<int>(std::lround(fv));
    const int a = static_cast<int>(std::floor(fu)), b = static_cast<int>(std::floor(fv));
    if (std::abs(fu - lu) * g.cell <= tolerance) {
      ++counts[packCell(lu - 1, b)];
      ++counts[packCell(lu, b)];
    }
    if (std::abs(fv - lv) * g.cell <= tolerance) {
      ++counts[packCell(a, lv - 1)];
      ++counts[packCell(a, lv)];
    }
  }
  return counts;
}

double refineTheta(const GridRadonTransform& t, const GridRadonPeak& peak) {
  const int n = t.numTheta(), m = t.numOffsets();
  auto best = [&](int it) {
    it = ((it % n) + n) % n;
    std::uint32_t r = 0, c = 0;
    for (int k = 0; k < m; ++k) {
      r = std::max(r, t.rowVotes(it, k));
      c = std::max(c, t.columnVotes(it, k));
    }
    return static_cast<double>(r + c);
  };
  const double vm = best(peak.theta_index - 1), v0 = best(peak.theta_index),
               vp = best(peak.theta_index + 1);
  const double den = vm - 2.0 * v0 + vp;
  double delta = den < 0.0 ? 0.5 * (vm - vp) / den : 0.0;
  delta = std::max(-0.5, std::min(0.5, delta));
  return t.theta(peak.theta_index) +
         delta * (t.theta(1) - t.theta(0) + (n == 1 ? 0.5 * M_PI : 0.0));
}

Eigen::Vector2d refineOffsets(const GridRadonTransform& t, const GridRadonPeak& peak,
                              double theta) {
  const double ct = std::cos(theta), st = std::sin(theta);
  const int n = t.numOffsets();
  const double cell = t.cell();
  double sx = 0, cx = 0, sy = 0, cy = 0;
  auto near = [n](int b, int centre) {
    const int d = std::abs(b - centre);
    return std::min(d, n - d) <= 1;
  };
  for (const Eigen::Vector2f& p : t.points()) {
    const Eigen::Vector2i b = t.bins(p, peak.theta_index);
    // Coordinates at the refined angle (a circular mean needs no wrapping).
    const double x = ct * p.x() + st * p.y(), y = -st * p.x() + ct * p.y();
    if (near(b.x(), peak.x_index)) {
      cx += std::cos(2 * M_PI * x / cell);
      sx += std::sin(2 * M_PI * x / cell);
    }
    if (near(b.y(), peak.y_index)) {
      cy += std::cos(2 * M_PI * y / cell);
      sy += std::sin(2 * M_PI * y / cell);
    }
  }
  const double step = t.step();
  const double ox = (sx == 0 && cx == 0)
                        ? (peak.x_index + 0.5) * step
                        : wrapPositive(std::atan2(sx, cx) / (2 * M_PI) * cell, cell);
  const double oy = (sy == 0 && cy == 0)
                        ? (peak.y_index + 0.5) * step
                        : wrapPositive(std::atan2(sy, cy) / (2 * M_PI) * cell, cell);
  return {ox, oy};
}

}  // namespace pcl_terrain
