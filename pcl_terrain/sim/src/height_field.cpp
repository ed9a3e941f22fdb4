// The DEM surface: bilinear heights, the surface measures of the labels, and the exact ray cast.
#include <pcl_terrain/sim/height_field.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace pcl_terrain::sim {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The four corner heights of cell (i, j) in the form a + b s + c r + e s r (s, r in [0, 1]).
struct Patch {
  double a = 0, b = 0, c = 0, e = 0;
  bool valid = false;
};

Patch patchOf(const HeightField& f, int i, int j) {
  const double h00 = f.at(i, j), h10 = f.at(i + 1, j), h01 = f.at(i, j + 1),
               h11 = f.at(i + 1, j + 1);
  Patch p;
  p.valid = std::isfinite(h00) && std::isfinite(h10) && std::isfinite(h01) && std::isfinite(h11);
  p.a = h00;
  p.b = h10 - h00;
  p.c = h01 - h00;
  p.e = h00 - h10 - h01 + h11;
  return p;
}

// Cell holding world (x, y) and the position (s, r) inside it; false off the grid. The last
// node row/column belongs to the last cell, so the far border is on the grid too.
bool locate(const HeightField& f, double x, double y, int& i, int& j, double& s, double& r) {
  const double u = (x - f.origin.x()) / f.resolution, v = (y - f.origin.y()) / f.resolution;
  if (!(u >= 0.0 && v >= 0.0 && u <= f.nx - 1 && v <= f.ny - 1)) return false;
  i = std::min(static_cast<int>(u), f.nx - 2);
  j = std::min(static_cast<int>(v), f.ny - 2);
  s = u - i;
  r = v - j;
  return true;
}

Eigen::Vector3f patchNormal(const Patch& p, double s, double r, double resolution) {
  const double hx = (p.b + p.e * r) / resolution, hy = (p.c + p.e * s) / resolution;
  return Eigen::Vector3d(-hx, -hy, 1.0).normalized().cast<float>();
}

// Smallest root of A x^2 + B x + C in [0, len]; false if none. Written to avoid cancellation; a
// root a rounding error outside the cell still counts, or rays through a cell corner would leak.
bool smallestRoot(double A, double B, double C, double len, double& x) {
  const double eps = 1e-9 * (1.0 + len);
  const double scale = std::abs(B) + std::abs(C) + 1e-300;
  if (std::abs(A) * std::max(1.0, len) < 1e-12 * scale) {  // linear
    if (B == 0.0) return false;
    x = -C / B;
    return x >= -eps && x <= len + eps;
  }
  const double disc = B * B - 4.0 * A * C;
  if (disc < 0.0) return false;
  const double q = -0.5 * (B + std::copysign(std::sqrt(disc), B));
  double x0 = q / A, x1 = q != 0.0 ? C / q : x0;
  if (x0 > x1) std::swap(x0, x1);
  for (const double c : {x0, x1})
    if (c >= -eps && c <= len + eps) {
      x = c;
      return true;
    }
  return false;
}

}  // namespace

float HeightField::heightAt(double x, double y) const {
  int i = 0, j = 0;
  double s = 0, r = 0;
  if (!locate(*this, x, y, i, j, s, r)) return std::numeric_limits<float>::quiet_NaN();
  const Patch p = patchOf(*this, i, j);
  if (!p.valid) return std::numeric_limits<float>::quiet_NaN();
  return static_cast<float>(p.a + p.b * s + p.c * r + p.e * s * r);
}

bool HeightField::normalAt(double x, double y, Eigen::Vector3f& normal) const {
  int i = 0, j = 0;
  double s = 0, r = 0;
  if (!locate(*this, x, y, i, j, s, r)) return false;
  const Patch p = patchOf(*this, i, j);
  if (!p.valid) return false;
  normal = patchNormal(p, s, r, resolution);
  return true;
}

bool demSizeFits(std::int64_t nx, std::int64_t ny, std::string& why) {
  const std::string size = std::to_string(nx) + " x " + std::to_string(ny) + " nodes";
  if (nx < 2 || ny < 2 || nx > kMaxDemNodes || ny > kMaxDemNodes) {
    why = size + " is outside 2 .. " + std::to_string(kMaxDemNodes) + " per axis";
    return false;
  }
  if (nx * ny > kMaxDemTotalNodes) {
    why = size + " is beyond the limit of " + std::to_string(kMaxDemTotalNodes) +
          " nodes (256 MiB of heights)";
    return false;
  }
  return true;
}

bool HeightField::finalize(std::string& error) {
  std::string why;
  if (!demSizeFits(nx, ny, why)) {
    error = "DEM size " + why;
    return false;
  }
  if (!(resolution > 0.0) || !(resolution <= kMaxDemResolution)) {
    char text[96];
    std::snprintf(text, sizeof text, "DEM resolution %g m is outside (0, %g] m", resolution,
                  kMaxDemResolution);
    error = text;
    return false;
  }
  if (!std::isfinite(origin.x()) || !std::isfinite(origin.y())) {
    error = "DEM origin is not finite";
    return false;
  }
  if (heights.size() != static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny)) {
    error = "DEM holds " + std::to_string(heights.size()) + " heights, not nx * ny";
    return false;
  }
  z_min = std::numeric_limits<float>::infinity();
  z_max = -z_min;
  for (const float h : heights) {
    if (std::isinf(h)) {
      error = "DEM has an infinite height (nodata must be NaN or the file's nodata value)";
      return false;
    }
    if (std::isnan(h)) continue;
    z_min = std::min(z_min, h);
    z_max = std::max(z_max, h);
  }
  if (!(z_min <= z_max)) {
    error = "DEM is nodata everywhere";
    return false;
  }
  return true;
}

SurfaceAt surfaceAt(const HeightField& f, double x, double y) {
  SurfaceAt out;
  int i = 0, j = 0;
  double s = 0, r = 0;
  if (!locate(f, x, y, i, j, s, r)) return out;
  const Patch p = patchOf(f, i, j);
  if (!p.valid) return out;
  out.valid = true;
  out.slope =
      std::acos(std::clamp(static_cast<double>(patchNormal(p, s, r, f.resolution).z()), -1.0, 1.0));
  // Nodes i-1 .. i+2, j-1 .. j+2 (clipped to the grid, nodata skipped): steps between neighbours
  // and the plane z = p0 + p1 u + p2 v through them, by least squares in node units.
  Eigen::Matrix3d AtA = Eigen::Matrix3d::Zero();
  Eigen::Vector3d Atb = Eigen::Vector3d::Zero();
  int n = 0;
  for (int jj = j - 1; jj <= j + 2; ++jj)
    for (int ii = i - 1; ii <= i + 2; ++ii) {
      const double h = f.at(ii, jj);
      if (!std::isfinite(h)) continue;
      const double right = ii + 1 <= i + 2 ? f.at(ii + 1, jj) : kNaN;
      const double up = jj + 1 <= j + 2 ? f.at(ii, jj + 1) : kNaN;
      for (const double hn : {right, up})
        if (std::isfinite(hn)) out.step = std::max(out.step, std::abs(hn - h));
      const Eigen::Vector3d a(1.0, ii - i, jj - j);
      AtA += a * a.transpose();
      Atb += a * h;
      ++n;
    }
  if (n >= 4) {
    const Eigen::Vector3d q = AtA.ldlt().solve(Atb);
    double ss = 0;
    for (int jj = j - 1; jj <= j + 2; ++jj)
      for (int ii = i - 1; ii <= i + 2; ++ii) {
        const double h = f.at(ii, jj);
        if (!std::isfinite(h)) continue;
        const double res = h - (q[0] + q[1] * (ii - i) + q[2] * (jj - j));
        ss += res * res;
      }
    out.roughness = std::sqrt(ss / n);
  }
  return out;
}

bool intersectHeightField(const HeightField& f, const Ray& ray, float t_min, float t_max,
                          Hit& hit) {
  if (f.nx < 2 || f.ny < 2) return false;
  // Grid units: u, v in nodes; z in metres. Clip the ray to the field's box first.
  const double res = f.resolution;
  const Eigen::Vector3d o((ray.origin.x() - f.origin.x()) / res,
                          (ray.origin.y() - f.origin.y()) / res, ray.origin.z());
  const Eigen::Vector3d d(ray.dir.x() / res, ray.dir.y() / res, ray.dir.z());
  const Eigen::Vector3d lo(0.0, 0.0, f.z_min), hi(f.nx - 1, f.ny - 1, f.z_max);
  double t0 = t_min, t1 = t_max;
  for (int a = 0; a < 3; ++a) {
    if (std::abs(d[a]) < 1e-15) {
      if (o[a] < lo[a] || o[a] > hi[a]) return false;
      continue;
    }
    double ta = (lo[a] - o[a]) / d[a], tb = (hi[a] - o[a]) / d[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  // Amanatides-Woo walk over the cells the ray's xy projection crosses, from t0 to t1.
  const Eigen::Vector3d p0 = o + t0 * d;
  int i = std::clamp(static_cast<int>(std::floor(p0.x())), 0, f.nx - 2);
  int j = std::clamp(static_cast<int>(std::floor(p0.y())), 0, f.ny - 2);
  const int step_i = d.x() > 0 ? 1 : -1, step_j = d.y() > 0 ? 1 : -1;
  const double inf = std::numeric_limits<double>::infinity();
  const double dt_i = std::abs(d.x()) > 1e-15 ? 1.0 / std::abs(d.x()) : inf;
  const double dt_j = std::abs(d.y()) > 1e-15 ? 1.0 / std::abs(d.y()) : inf;
  double next_i = dt_i == inf ? inf : ((step_i > 0 ? i + 1 : i) - o.x()) / d.x();
  double next_j = dt_j == inf ? inf : ((step_j > 0 ? j + 1 : j) - o.y()) / d.y();
  double t_enter = t0;
  while (t_enter <= t1) {
    const double t_exit = std::min({next_i, next_j, t1});
    const Patch p = patchOf(f, i, j);
    if (p.valid) {
      // z(t) - h(s(t), r(t)) = 0 with t = t_enter + x, s = s0 + ds x, r = r0 + dr x.
      const double s0 = o.x() + t_enter * d.x() - i, r0 = o.y() + t_enter * d.y() - j;
      const double z0 = o.z() + t_enter * d.z();
      const double A = -p.e * d.x() * d.y();
      const double B = d.z() - p.b * d.x() - p.c * d.y() - p.e * (s0 * d.y() + r0 * d.x());
      const double C = z0 - (p.a + p.b * s0 + p.c * r0 + p.e * s0 * r0);
      double x = 0;
      if (smallestRoot(A, B, C, t_exit - t_enter, x)) {
        const double t = t_enter + x;
        if (t > t_min && t < t_max) {
          const double s = std::clamp(s0 + d.x() * x, 0.0, 1.0),
                       r = std::clamp(r0 + d.y() * x, 0.0, 1.0);
          hit.t = static_cast<float>(t);
          hit.normal = patchNormal(p, s, r, res);
          hit.face = static_cast<std::uint32_t>(j * (f.nx - 1) + i);
          hit.planar = true;
          return true;
        }
      }
    }
    if (t_exit >= t1) break;
    if (next_i <= next_j) {
      i += step_i;
      next_i += dt_i;
    } else {
      j += step_j;
      next_j += dt_j;
    }
    if (i < 0 || j < 0 || i > f.nx - 2 || j > f.ny - 2) break;
    t_enter = t_exit;
  }
  return false;
}

Primitive makeHeightField(std::shared_ptr<const HeightField> field) {
  Primitive p;
  p.shape = Shape::HeightField;
  p.kind = SurfaceKind::Regolith;
  p.height_field = std::move(field);
  p.reflectivity = 0.35f;  // as the planetary scenes' regolith
  p.texture = 0.8f;
  p.finalize();
  return p;
}

}  // namespace pcl_terrain::sim
