// Analytic ray-primitive intersections. Each routine returns the nearest t in (t_min, t_max).
#include <pcl_terrain/sim/height_field.h>
#include <pcl_terrain/sim/primitive.h>
#include <pcl_terrain/sim/random.h>
#include <pcl_terrain/sim/stepfield.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace pcl_terrain::sim {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

// Every shape reports its hit the same way; returns true so that a routine can end with it.
bool recordHit(Hit& h, float t, const Eigen::Vector3f& normal, std::uint32_t face, bool planar) {
  h.t = t;
  h.normal = normal;
  h.face = face;
  h.planar = planar;
  return true;
}

// The outward normal of a slab face in the box's own axes (face = 2*axis + max side).
Eigen::Vector3f slabNormal(int face) {
  Eigen::Vector3f n = Eigen::Vector3f::Zero();
  n[face / 2] = (face % 2) ? 1.f : -1.f;
  return n;
}

// Slab test against an axis-aligned box [lo, hi] in local coordinates; face = 2*axis + (max side).
bool slab(const Eigen::Vector3f& o, const Eigen::Vector3f& d, const Eigen::Vector3f& lo,
          const Eigen::Vector3f& hi, float t_min, float t_max, float& t_out, int& face_out) {
  float t0 = -kInf, t1 = kInf;
  int face0 = -1;
  for (int a = 0; a < 3; ++a) {
    if (std::abs(d[a]) < 1e-12f) {
      if (o[a] < lo[a] || o[a] > hi[a]) return false;
      continue;
    }
    const float inv = 1.f / d[a];
    float ta = (lo[a] - o[a]) * inv, tb = (hi[a] - o[a]) * inv;
    int fa = 2 * a, fb = 2 * a + 1;
    if (ta > tb) {
      std::swap(ta, tb);
      std::swap(fa, fb);
    }
    if (ta > t0) {
      t0 = ta;
      face0 = fa;
    }
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  // Rays starting inside a box see nothing of it (we never place the sensor inside a solid).
  if (face0 < 0 || t0 <= t_min || t0 >= t_max) return false;
  t_out = t0;
  face_out = face0;
  return true;
}

bool hitPlane(const Primitive& p, const Ray& r, float t_min, float t_max, Hit& h) {
  const Eigen::Vector3f n = p.axes.col(2);
  const float dn = n.dot(r.dir);
  if (dn >= -1e-9f) return false;  // back side or parallel
  const float t = n.dot(p.centre - r.origin) / dn;
  if (t <= t_min || t >= t_max) return false;
  return recordHit(h, t, n, 0, true);
}

bool hitBox(const Primitive& p, const Ray& r, float t_min, float t_max, Hit& h) {
  const Eigen::Vector3f o = p.axes.transpose() * (r.origin - p.centre);
  const Eigen::Vector3f d = p.axes.transpose() * r.dir;
  float t;
  int face;
  if (!slab(o, d, -p.size, p.size, t_min, t_max, t, face)) return false;
  return recordHit(h, t, p.axes * slabNormal(face), static_cast<std::uint32_t>(face), true);
}

bool hitCylinder(const Primitive& p, const Ray& r, float t_min, float t_max, Hit& h) {
  const float R = p.size.x(), H = p.size.z();
  const Eigen::Vector3f o = r.origin - p.centre;
  const Eigen::Vector3f& d = r.dir;
  float best = t_max;
  bool found = false;
  const float a = d.x() * d.x() + d.y() * d.y();
  if (a > 1e-12f) {
    const float b = o.x() * d.x() + o.y() * d.y();
    const float c = o.x() * o.x() + o.y() * o.y() - R * R;
    const float disc = b * b - a * c;
    if (disc >= 0.f) {
      const float t = (-b - std::sqrt(disc)) / a;
      const float z = o.z() + t * d.z();
      if (t > t_min && t < best && z >= 0.f && z <= H) {
        best = t;
        found = recordHit(h, t, Eigen::Vector3f(o.x() + t * d.x(), o.y() + t * d.y(), 0.f) / R, 0,
                          false);
      }
    }
  }
  if (std::abs(d.z()) > 1e-12f && d.z() < 0.f) {  // top cap, seen from above
    const float t = (H - o.z()) / d.z();
    const float x = o.x() + t * d.x(), y = o.y() + t * d.y();
    if (t > t_min && t < best && x * x + y * y <= R * R)
      found = recordHit(h, t, Eigen::Vector3f::UnitZ(), 1, true);
  }
  return found;
}

// Ray against an axis-aligned ellipsoid: entry and exit distances.
bool ellipsoidSpan(const Primitive& p, const Ray& r, float& t0, float& t1) {
  const Eigen::Vector3f o = (r.origin - p.centre).cwiseQuotient(p.size);
  const Eigen::Vector3f d = r.dir.cwiseQuotient(p.size);
  const float a = d.squaredNorm(), b = o.dot(d), c = o.squaredNorm() - 1.f;
  const float disc = b * b - a * c;
  if (disc < 0.f) return false;
  const float s = std::sqrt(disc);
  t0 = (-b - s) / a;
  t1 = (-b + s) / a;
  return true;
}

bool hitEllipsoid(const Primitive& p, const Ray& r, float t_min, float t_max, Hit& h) {
  float t0, t1;
  if (!ellipsoidSpan(p, r, t0, t1) || t0 <= t_min || t0 >= t_max) return false;
  const Eigen::Vector3f q = r.origin + t0 * r.dir - p.centre;
  return recordHit(h, t0, q.cwiseQuotient(p.size.cwiseProduct(p.size)).normalized(), 0, false);
}

// Volumetric scatter: the ray travels an exponentially distributed free path inside the ellipsoid
// (Beer-Lambert), so a bush returns points spread through its volume, as real ones do.
bool hitScatter(const Primitive& p, const Ray& r, float t_min, float t_max, std::uint64_t key,
                Hit& h) {
  float t0, t1;
  if (!ellipsoidSpan(p, r, t0, t1)) return false;
  t0 = std::max(t0, t_min);
  if (t1 <= t0) return false;
  Rng rng(key, 0x5CA7u);
  const float s = static_cast<float>(-p.free_path * std::log(1.0 - rng.uniform()));
  const float t = t0 + s;
  if (t >= t1 || t >= t_max) return false;
  Eigen::Vector3f n(static_cast<float>(rng.normal()), static_cast<float>(rng.normal()),
                    static_cast<float>(rng.normal()));
  n = n.normalized();
  if (n.dot(r.dir) > 0.f) n = -n;  // leaves face the sensor
  return recordHit(h, t, n, 0, false);
}

// Post grid: 2-D DDA over the cells the ray crosses, a slab test against each post's column.
bool hitPostGrid(const Stepfield& f, const Ray& r, float t_min, float t_max, Hit& h) {
  const float c = std::cos(f.yaw), s = std::sin(f.yaw);
  const Eigen::Vector3f rel = r.origin - Eigen::Vector3f(f.origin.x(), f.origin.y(), f.base_z);
  // world -> grid: rotate by -yaw
  const Eigen::Vector3f o(c * rel.x() + s * rel.y(), -s * rel.x() + c * rel.y(), rel.z());
  const Eigen::Vector3f d(c * r.dir.x() + s * r.dir.y(), -s * r.dir.x() + c * r.dir.y(), r.dir.z());
  const float top = f.maxHeight();
  if (top <= 0.f) return false;
  // Clip to the grid's bounding box.
  float tb0 = t_min, tb1 = t_max;
  const float lo[3] = {0.f, 0.f, 0.f}, hi[3] = {f.nx * f.cell, f.ny * f.cell, top};
  for (int a = 0; a < 3; ++a) {
    if (std::abs(d[a]) < 1e-12f) {
      if (o[a] < lo[a] || o[a] > hi[a]) return false;
      continue;
    }
    float ta = (lo[a] - o[a]) / d[a], tc = (hi[a] - o[a]) / d[a];
    if (ta > tc) std::swap(ta, tc);
    tb0 = std::max(tb0, ta);
    tb1 = std::min(tb1, tc);
    if (tb0 > tb1) return false;
  }
  const float xs = o.x() + tb0 * d.x(), ys = o.y() + tb0 * d.y();
  int i = std::clamp(static_cast<int>(std::floor(xs / f.cell)), 0, f.nx - 1);
  int j = std::clamp(static_cast<int>(std::floor(ys / f.cell)), 0, f.ny - 1);
  const int si = d.x() > 0 ? 1 : -1, sj = d.y() > 0 ? 1 : -1;
  const float dtx = std::abs(d.x()) > 1e-12f ? f.cell / std::abs(d.x()) : kInf;
  const float dty = std::abs(d.y()) > 1e-12f ? f.cell / std::abs(d.y()) : kInf;
  float tx = std::abs(d.x()) > 1e-12f ? ((i + (si > 0 ? 1 : 0)) * f.cell - o.x()) / d.x() : kInf;
  float ty = std::abs(d.y()) > 1e-12f ? ((j + (sj > 0 ? 1 : 0)) * f.cell - o.y()) / d.y() : kInf;
  float t_cell_in = tb0;
  while (i >= 0 && j >= 0 && i < f.nx && j < f.ny && t_cell_in <= tb1) {
    const float t_cell_out = std::min({tx, ty, tb1});
    const float hgt = f.heights[static_cast<std::size_t>(j) * f.nx + i];
    if (hgt > 0.f) {
      float t;
      int face;
      const Eigen::Vector3f blo(i * f.cell, j * f.cell, 0.f),
          bhi((i + 1) * f.cell, (j + 1) * f.cell, hgt);
      if (slab(o, d, blo, bhi, std::max(t_min, t_cell_in - 1e-5f),
               std::min(t_max, t_cell_out + 1e-5f), t, face)) {
        const Eigen::Vector3f nl = slabNormal(face);
        return recordHit(h, t,
                         Eigen::Vector3f(c * nl.x() - s * nl.y(), s * nl.x() + c * nl.y(), nl.z()),
                         static_cast<std::uint32_t>((j * f.nx + i) * 6 + face), true);
      }
    }
    if (tx < ty) {
      t_cell_in = tx;
      tx += dtx;
      i += si;
    } else {
      t_cell_in = ty;
      ty += dty;
      j += sj;
    }
  }
  return false;
}

}  // namespace

void Primitive::finalize() {
  switch (shape) {
    case Shape::Plane:
      bound_radius = 0.f;
      break;
    case Shape::Box:
      bound_centre = centre;
      bound_radius = size.norm();
      break;
    case Shape::Cylinder:
      bound_centre = centre + Eigen::Vector3f(0, 0, 0.5f * size.z());
      bound_radius = std::sqrt(size.x() * size.x() + 0.25f * size.z() * size.z());
      break;
    case Shape::Ellipsoid:
    case Shape::Scatter:
      bound_centre = centre;
      bound_radius = size.maxCoeff();
      break;
    case Shape::PostGrid:
    case Shape::HeightField:
      bound_radius = 0.f;
      break;  // the grid clips to its own box
  }
}

bool intersect(const Primitive& p, const Ray& ray, float t_min, float t_max, std::uint64_t rng_key,
               const std::vector<Stepfield>& stepfields, Hit& hit) {
  if (p.bound_radius > 0.f) {  // bounding-sphere cull: cheap reject of most rays
    const Eigen::Vector3f oc = p.bound_centre - ray.origin;
    const float tc = oc.dot(ray.dir);
    const float d2 = oc.squaredNorm() - tc * tc;
    if (d2 > p.bound_radius * p.bound_radius) return false;
    if (tc + p.bound_radius <= t_min || tc - p.bound_radius >= t_max) return false;
  }
  switch (p.shape) {
    case Shape::Plane:
      return hitPlane(p, ray, t_min, t_max, hit);
    case Shape::Box:
      return hitBox(p, ray, t_min, t_max, hit);
    case Shape::Cylinder:
      return hitCylinder(p, ray, t_min, t_max, hit);
    case Shape::Ellipsoid:
      return hitEllipsoid(p, ray, t_min, t_max, hit);
    case Shape::Scatter:
      return hitScatter(p, ray, t_min, t_max, rng_key, hit);
    case Shape::PostGrid:
      if (p.post_grid < 0 || p.post_grid >= static_cast<int>(stepfields.size())) return false;
      return hitPostGrid(stepfields[static_cast<std::size_t>(p.post_grid)], ray, t_min, t_max, hit);
    case Shape::HeightField:
      return p.height_field && intersectHeightField(*p.height_field, ray, t_min, t_max, hit);
  }
  return false;
}

Eigen::Matrix3f rotZ(float yaw) {
  Eigen::Matrix3f m;
  const float c = std::cos(yaw), s = std::sin(yaw);
  m << c, -s, 0, s, c, 0, 0, 0, 1;
  return m;
}
Eigen::Matrix3f rotY(float pitch) {
  Eigen::Matrix3f m;
  const float c = std::cos(pitch), s = std::sin(pitch);
  m << c, 0, s, 0, 1, 0, -s, 0, c;
  return m;
}
Eigen::Matrix3f rotX(float roll) {
  Eigen::Matrix3f m;
  const float c = std::cos(roll), s = std::sin(roll);
  m << 1, 0, 0, 0, c, -s, 0, s, c;
  return m;
}

}  // namespace pcl_terrain::sim
