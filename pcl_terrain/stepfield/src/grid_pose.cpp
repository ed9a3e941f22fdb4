#include <pcl_terrain/stepfield/grid_frame.h>
#include <pcl_terrain/stepfield/grid_pose.h>

#include <algorithm>
#include <cmath>

namespace pcl_terrain {

double wrapPositive(double v, double m) {
  double r = std::fmod(v, m);
  if (r < 0.0) r += m;
  return r >= m ? 0.0 : r;
}

Eigen::Vector2d GridPose::toGrid(const Eigen::Vector2d& p) const {
  return GridFrame(*this).toGrid(p);
}

Eigen::Vector2d GridPose::fromGrid(const Eigen::Vector2d& uv) const {
  const double c = std::cos(theta), s = std::sin(theta);
  return {c * uv.x() - s * uv.y(), s * uv.x() + c * uv.y()};
}

Eigen::Vector2i GridPose::cellOf(const Eigen::Vector2d& p) const {
  return GridFrame(*this).cellOf(p);
}

Eigen::Vector2d GridPose::cellCentre(int a, int b) const {
  return fromGrid({offset_x + (a + 0.5) * cell, offset_y + (b + 0.5) * cell});
}

GridPose GridPose::shiftedOrigin(const Eigen::Vector2d& origin) const {
  // u' = u - u(origin): the lines move by the origin's grid coordinates.
  const Eigen::Vector2d o = toGrid(origin);
  GridPose g = *this;
  g.offset_x = wrapPositive(offset_x - o.x(), cell);
  g.offset_y = wrapPositive(offset_y - o.y(), cell);
  return g;
}

GridPose GridPose::normalised() const {
  GridPose g = *this;
  const double quarter = 0.5 * M_PI;
  // Each quarter turn maps (theta, ox, oy) to (theta - 90 deg, -oy, ox).
  long turns = static_cast<long>(std::floor(g.theta / quarter));
  g.theta -= turns * quarter;
  if (g.theta >= quarter) {
    g.theta -= quarter;
    ++turns;
  }
  turns = ((turns % 4) + 4) % 4;
  for (long k = 0; k < turns; ++k) {
    const double ox = g.offset_x, oy = g.offset_y;
    g.offset_x = -oy;
    g.offset_y = ox;
  }
  g.offset_x = wrapPositive(g.offset_x, cell);
  g.offset_y = wrapPositive(g.offset_y, cell);
  return g;
}

GridPoseError compareGrids(const GridPose& a, const GridPose& b, const Eigen::Vector2d& at) {
  const GridPose na = a.shiftedOrigin(at).normalised(), nb = b.shiftedOrigin(at).normalised();
  auto circ = [&](double d) {
    const double w = wrapPositive(d, na.cell);
    return std::min(w, na.cell - w);
  };
  GridPoseError best{1e9, 1e9};
  // Try b itself and b turned by +-90 deg so that the angles are compared across the wrap.
  for (int k = -1; k <= 1; ++k) {
    GridPose t = nb;
    if (k == 1) {
      t.theta += 0.5 * M_PI;
      const double ox = t.offset_x;
      t.offset_x = t.offset_y;
      t.offset_y = -ox;
    }
    if (k == -1) {
      t.theta -= 0.5 * M_PI;
      const double ox = t.offset_x;
      t.offset_x = -t.offset_y;
      t.offset_y = ox;
    }
    GridPoseError e;
    e.theta = std::abs(na.theta - t.theta);
    e.offset = std::max(circ(na.offset_x - t.offset_x), circ(na.offset_y - t.offset_y));
    if (e.theta < best.theta - 1e-12 ||
        (std::abs(e.theta - best.theta) < 1e-12 && e.offset < best.offset))
      best = e;
  }
  return best;
}

}  // namespace pcl_terrain
