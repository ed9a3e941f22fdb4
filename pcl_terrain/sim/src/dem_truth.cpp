// The DEM truth rule of docs/DEM.md: placement on the footprint, the class of the corridor ahead.
#include <pcl_terrain/sim/dem_truth.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <vector>

namespace pcl_terrain::sim {
namespace {

// A DEM node inside a robot-frame rectangle: grid index, robot-frame position, height.
struct Node {
  int i = 0, j = 0;
  double xr = 0, yr = 0, z = 0;
};

struct Region {
  std::vector<Node> nodes;
  bool nodata = false;    // a node of the rectangle has no data
  bool off_grid = false;  // the rectangle leaves the grid
};

// The nodes with robot-frame x in [x0, x1] and |y| <= half_width, for a robot at (x, y, yaw).
Region nodesIn(const HeightField& f, double x, double y, double yaw, double x0, double x1,
               double half_width) {
  Region out;
  const double c = std::cos(yaw), s = std::sin(yaw);
  double u_lo = 1e300, u_hi = -1e300, v_lo = 1e300, v_hi = -1e300;
  for (const double a : {x0, x1})
    for (const double b : {-half_width, half_width}) {
      const double wx = x + c * a - s * b, wy = y + s * a + c * b;
      u_lo = std::min(u_lo, (wx - f.origin.x()) / f.resolution);
      u_hi = std::max(u_hi, (wx - f.origin.x()) / f.resolution);
      v_lo = std::min(v_lo, (wy - f.origin.y()) / f.resolution);
      v_hi = std::max(v_hi, (wy - f.origin.y()) / f.resolution);
    }
  if (u_lo < 0 || v_lo < 0 || u_hi > f.nx - 1 || v_hi > f.ny - 1) {
    out.off_grid = true;
    return out;
  }
  const int i0 = std::max(0, static_cast<int>(std::ceil(u_lo - 1e-6))),
            i1 = std::min(f.nx - 1, static_cast<int>(std::floor(u_hi + 1e-6)));
  const int j0 = std::max(0, static_cast<int>(std::ceil(v_lo - 1e-6))),
            j1 = std::min(f.ny - 1, static_cast<int>(std::floor(v_hi + 1e-6)));
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i) {
      const Eigen::Vector2d w = f.node(i, j);
      const double dx = w.x() - x, dy = w.y() - y;
      const double xr = c * dx + s * dy, yr = -s * dx + c * dy;
      // 1 nm slack: a node on the border stays in whatever the rounding of its position.
      if (xr < x0 - 1e-9 || xr > x1 + 1e-9 || std::abs(yr) > half_width + 1e-9) continue;
      const float h = f.at(i, j);
      if (!std::isfinite(h)) out.nodata = true;
      out.nodes.push_back({i, j, xr, yr, h});
    }
  return out;
}

// Least-squares plane z = p0 + p1 xr + p2 yr through the nodes.
Eigen::Vector3d fitPlane(const std::vector<Node>& nodes) {
  Eigen::Matrix3d AtA = Eigen::Matrix3d::Zero();
  Eigen::Vector3d Atb = Eigen::Vector3d::Zero();
  for (const Node& n : nodes) {
    const Eigen::Vector3d a(1.0, n.xr, n.yr);
    AtA += a * a.transpose();
    Atb += a * n.z;
  }
  return AtA.ldlt().solve(Atb);
}

double maxResidual(const std::vector<Node>& nodes, const Eigen::Vector3d& p) {
  double r = 0.0;
  for (const Node& n : nodes) r = std::max(r, std::abs(n.z - (p[0] + p[1] * n.xr + p[2] * n.yr)));
  return r;
}

// The best split of the corridor across the heading into a near and a far plane: the one with the
// smallest worst residual, each side at least three nodes. Returns false if there is none.
struct Split {
  double at = 0.0, residual = 1e300, rise = 0.0;  // x [m], worst residual [m], far - near at x [m]
};
bool bestSplit(std::vector<Node> nodes, Split& best) {
  std::sort(nodes.begin(), nodes.end(), [](const Node& a, const Node& b) { return a.xr < b.xr; });
  bool found = false;
  for (std::size_t k = 3; k + 3 <= nodes.size(); ++k) {
    if (nodes[k].xr - nodes[k - 1].xr < 1e-9) continue;  // split between distinct x only
    const std::vector<Node> near(nodes.begin(), nodes.begin() + static_cast<std::ptrdiff_t>(k));
    const std::vector<Node> far(nodes.begin() + static_cast<std::ptrdiff_t>(k), nodes.end());
    const Eigen::Vector3d pn = fitPlane(near), pf = fitPlane(far);
    const double res = std::max(maxResidual(near, pn), maxResidual(far, pf));
    if (res < best.residual) {
      best.residual = res;
      best.at = 0.5 * (nodes[k].xr + nodes[k - 1].xr);
      best.rise = (pf[0] + pf[1] * best.at) - (pn[0] + pn[1] * best.at);  // on the centre line
      found = true;
    }
  }
  return found;
}

}  // namespace

void DemRobot::validate() const {
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!positive(limits.max_step)) throw std::invalid_argument("robot: max step must be > 0 m");
  if (!positive(limits.max_incline) || limits.max_incline >= M_PI / 2)
    throw std::invalid_argument("robot: max incline must be in (0, 90) deg");
  if (!positive(footprint_length) || !positive(footprint_width))
    throw std::invalid_argument("robot: footprint length and width must be > 0 m");
  if (!std::isfinite(ahead_near) || !std::isfinite(ahead_far) || ahead_near < 0.0 ||
      ahead_far <= ahead_near)
    throw std::invalid_argument("robot: the corridor needs 0 <= ahead near < ahead far [m]");
  if (!(ramp_min_incline >= 0.0) || !(ramp_min_incline < M_PI / 2))
    throw std::invalid_argument("robot: the ramp incline must be in [0, 90) deg");
}

DemPlacement placeRobot(const HeightField& f, double x, double y, double yaw,
                        const DemRobot& robot) {
  DemPlacement out;
  out.pose = {static_cast<float>(x), static_cast<float>(y), 0.f, static_cast<float>(yaw)};
  const Region r = nodesIn(f, x, y, yaw, -0.5 * robot.footprint_length,
                           0.5 * robot.footprint_length, 0.5 * robot.footprint_width);
  if (r.off_grid || r.nodata || r.nodes.size() < 3) {
    out.reason = r.off_grid ? "footprint off the grid"
                 : r.nodata ? "footprint on nodata"
                            : "footprint holds < 3 nodes";
    return out;
  }
  const Eigen::Vector3d p = fitPlane(r.nodes);
  if (std::atan(std::hypot(p[1], p[2])) > robot.limits.max_incline) {
    out.reason = "footprint steeper than the incline limit";
    return out;
  }
  out.pose.z = static_cast<float>(p[0]);
  // The body's z is the plane normal: Ry(pitch) Rx(roll) e_z = n (sensor_mount.h's rotation).
  const double norm = std::sqrt(1.0 + p[1] * p[1] + p[2] * p[2]);
  out.pitch = -std::atan(p[1]);
  out.roll = std::asin(p[2] / norm);
  out.valid = true;
  return out;
}

DemTruth demTruth(const HeightField& f, const RobotPose& pose, const DemRobot& robot) {
  DemTruth t;
  const Region r = nodesIn(f, pose.x, pose.y, pose.yaw, robot.ahead_near, robot.ahead_far,
                           0.5 * robot.footprint_width);
  t.nodes = r.nodes.size();
  // Three nodes across the corridor at least, or its steps and relief are not resolved.
  if (r.off_grid || r.nodata || robot.footprint_width < 2.0 * f.resolution) {
    t.reason = r.off_grid ? "corridor off the grid"
               : r.nodata ? "corridor on nodata"
                          : "DEM too coarse for the corridor width";
    return t;
  }
  std::vector<Node> nodes = r.nodes;
  for (Node& n : nodes) n.z -= pose.z;  // heights above the robot's ground
  const Eigen::Vector3d p = fitPlane(nodes);
  t.incline = std::atan(std::hypot(p[1], p[2]));
  std::map<std::pair<int, int>, double> height;
  for (const Node& n : nodes) {
    height[{n.i, n.j}] = n.z;
    t.max_residual = std::max(t.max_residual, std::abs(n.z - (p[0] + p[1] * n.xr + p[2] * n.yr)));
  }
  const auto find = [&](int i, int j, double& h) {
    const auto it = height.find({i, j});
    if (it == height.end()) return false;
    h = it->second;
    return true;
  };
  std::size_t cells = 0, steep = 0;
  const double tan_limit = std::tan(robot.limits.max_incline);
  for (const Node& n : nodes) {
    double h10 = 0, h01 = 0, h11 = 0;
    const bool right = find(n.i + 1, n.j, h10), up = find(n.i, n.j + 1, h01);
    if (right) t.max_jump = std::max(t.max_jump, std::abs(h10 - n.z));
    if (up) t.max_jump = std::max(t.max_jump, std::abs(h01 - n.z));
    if (right && up && find(n.i + 1, n.j + 1, h11)) {
      ++cells;
      const double gx = 0.5 * (h10 - n.z + h11 - h01) / f.resolution;
      const double gy = 0.5 * (h01 - n.z + h11 - h10) / f.resolution;
      steep += std::hypot(gx, gy) > tan_limit ? 1 : 0;
    }
  }
  t.steep_share = cells ? static_cast<double>(steep) / static_cast<double>(cells) : 0.0;
  t.valid = true;
  const double max_step = robot.limits.max_step + 1e-6;  // a 0.2 m jump passes a 0.2 m limit
  Split split;
  if (t.max_jump > max_step && bestSplit(nodes, split)) {
    t.split_residual = split.residual;
    t.split_at = split.at;
  }
  if (t.max_jump > max_step && split.residual <= 0.5 * max_step &&
      std::abs(split.rise) > max_step) {
    // A clean edge across the heading: which side is higher says step up (plateau) or down.
    t.kind = DemKind::Step;
    t.terrain_class = split.rise > 0 ? TerrainClass::Plateau : TerrainClass::Canyon;
    t.passable = false;
  } else if (t.max_jump > max_step || t.max_residual > max_step) {
    t.kind = DemKind::Obstacle;
    t.terrain_class = TerrainClass::Obstacle;
    t.passable = false;
  } else if (t.incline >= robot.ramp_min_incline) {
    t.kind = DemKind::Ramp;
    t.terrain_class = TerrainClass::Ramp;
    t.passable = t.incline <= robot.limits.max_incline;
  } else {
    t.kind = DemKind::Floor;
    t.terrain_class = TerrainClass::Floor;
    t.passable = true;
  }
  return t;
}

SurfaceKind classifySurface(const SurfaceAt& s, const RobotLimits& limits, bool& drivable) {
  drivable = false;
  if (!s.valid) return SurfaceKind::None;
  if (s.step > limits.max_step + 1e-6 || s.roughness > 0.5 * limits.max_step)
    return SurfaceKind::Rock;
  if (s.slope > limits.max_incline) return SurfaceKind::CraterRim;
  drivable = true;
  return s.slope >= 5.0 * M_PI / 180 ? SurfaceKind::Ramp : SurfaceKind::Regolith;
}

}  // namespace pcl_terrain::sim
