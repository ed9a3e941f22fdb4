#include "pcl_terrain/hough/dominant_plane.h"

#include <pcl_terrain/common/angles.h>
#include <pcl_terrain/hough/plane_hough_space.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace pcl_terrain {

namespace {

// A rotation whose third row is up (unit): the local frame of a vote around up.
Eigen::Matrix3f frameWithUp(const Eigen::Vector3f& up) {
  const Eigen::Vector3f z = up.normalized();
  const Eigen::Vector3f helper =
      std::abs(z.x()) < 0.9f ? Eigen::Vector3f::UnitX() : Eigen::Vector3f::UnitY();
  const Eigen::Vector3f x = helper.cross(z).normalized().cross(z).normalized() * -1.0f;
  const Eigen::Vector3f y = z.cross(x);
  Eigen::Matrix3f r;
  r.row(0) = x;
  r.row(1) = y;
  r.row(2) = z;
  return r;
}

struct Fit {
  bool ok = false;
  Eigen::Vector3d normal, point;
};

// Least-squares plane of the selected points (coordinates relative to the centroid).
Fit fitPlane(const std::vector<Eigen::Vector3d>& pts, const std::vector<int>& selected) {
  Fit f;
  if (selected.size() < 3) return f;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (int i : selected) mean += pts[i];
  mean /= static_cast<double>(selected.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (int i : selected) {
    const Eigen::Vector3d d = pts[i] - mean;
    cov += d * d.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(cov);
  f.normal = solver.eigenvectors().col(0).normalized();
  f.point = mean;
  f.ok = f.normal.allFinite();
  return f;
}

std::vector<int> within(const std::vector<Eigen::Vector3d>& pts, const Eigen::Vector3d& n,
                        const Eigen::Vector3d& p0, double band) {
  std::vector<int> out;
  for (std::size_t i = 0; i < pts.size(); ++i)
    if (std::abs(n.dot(pts[i] - p0)) <= band) out.push_back(static_cast<int>(i));
  return out;
}

// Whether a normal (input frame) lies in the search cone of the local frame r.
bool inCone(const Eigen::Matrix3f& r, const Eigen::Vector3d& n, const PlaneSearch& s) {
  const Eigen::Vector3d l = r.cast<double>() * n;
  if (!(std::abs(l.z()) > 1e-9)) return false;
  const double slack = 0.5 * s.angular_resolution;
  return std::abs(std::atan(l.x() / l.z())) <= s.max_rho_x + slack &&
         std::abs(std::atan(l.y() / l.z())) <= s.max_rho_y + slack;
}

}  // namespace

PlaneSearch PlaneSearch::anyOrientation() {
  PlaneSearch s;
  s.orientations = {Eigen::Matrix3f::Identity(), frameWithUp(Eigen::Vector3f::UnitX()),
                    frameWithUp(Eigen::Vector3f::UnitY())};
  return s;
}

PlaneSearch PlaneSearch::normalNear(const Eigen::Vector3f& axis, double eps) {
  PlaneSearch s;
  s.orientations = {frameWithUp(axis)};
  s.max_rho_x = s.max_rho_y = eps;
  // A few samples across the cone, however narrow it is.
  s.angular_resolution = std::min(s.angular_resolution, std::max(eps / 2.0, deg2rad(0.25)));
  return s;
}

PlaneSearch PlaneSearch::parallelTo(const Eigen::Vector3f& axis, double eps) {
  PlaneSearch s;
  const Eigen::Vector3f a = axis.normalized();
  const Eigen::Matrix3f around = frameWithUp(a);  // rows 0 and 1 span the plane perpendicular to a
  s.orientations.clear();
  for (int k = 0; k < 3; ++k) {
    const float t = static_cast<float>(deg2rad(60.0 * k));
    const Eigen::Vector3f up =
        std::cos(t) * around.row(0).transpose() + std::sin(t) * around.row(1).transpose();
    // local z = up (a normal direction), local y = the axis: rho_y tilts the normal towards it.
    Eigen::Matrix3f r;
    r.row(2) = up;
    r.row(1) = a;
    r.row(0) = a.cross(up);
    s.orientations.push_back(r);
  }
  s.max_rho_x = deg2rad(30.0) + 1e-3;  // three ups 60 deg apart cover the half circle of normals
  s.max_rho_y = eps;
  s.angular_resolution = std::min(s.angular_resolution, std::max(eps / 2.0, deg2rad(0.25)));
  return s;
}

void PlaneSearch::validate() const {
  auto require = [](bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument("plane search: " + what);
  };
  require(!orientations.empty(), "needs at least one orientation");
  for (const Eigen::Matrix3f& r : orientations)
    require(r.allFinite() &&
                (r * r.transpose() - Eigen::Matrix3f::Identity()).cwiseAbs().maxCoeff() < 1e-4,
            "orientations must be rotations");
  const double limit = deg2rad(89.0) + 1e-9;
  require(std::isfinite(max_rho_x) && max_rho_x > 0 && max_rho_x <= limit,
          "max_rho_x must be in (0, 89] deg");
  require(std::isfinite(max_rho_y) && max_rho_y > 0 && max_rho_y <= limit,
          "max_rho_y must be in (0, 89] deg");
  require(std::isfinite(angular_resolution) && angular_resolution > 0,
          "angular resolution must be > 0");
  require(max_distance_bins >= 1, "max_distance_bins must be >= 1");
}

DominantPlane findDominantPlane(const float* x, const float* y, const float* z, std::size_t n,
                                const PlaneSearch& search, double threshold, VoteKernel kernel) {
  search.validate();
  if (!std::isfinite(threshold) || threshold <= 0.0)
    throw std::invalid_argument(
        "plane search: the distance threshold must be a finite value > 0 m");
  DominantPlane out;
  // Finite points, relative to their centroid in double precision.
  std::vector<int> index;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < n; ++i)
    if (std::isfinite(x[i]) && std::isfinite(y[i]) && std::isfinite(z[i])) {
      index.push_back(static_cast<int>(i));
      centroid += Eigen::Vector3d(x[i], y[i], z[i]);
    }
  if (index.size() < 3) return out;
  centroid /= static_cast<double>(index.size());
  std::vector<Eigen::Vector3d> pts(index.size());
  double radius = 0.0;
  for (std::size_t k = 0; k < index.size(); ++k) {
    const int i = index[k];
    pts[k] = Eigen::Vector3d(x[i], y[i], z[i]) - centroid;
    radius = std::max(radius, pts[k].norm());
  }

  // Votes around every up; the fullest bin over all of them wins (ties: the first orientation).
  const double d_resolution =
      std::max(2.0 * threshold, 2.0 * (radius + threshold) / search.max_distance_bins);
  std::vector<float> lx(pts.size()), ly(pts.size()), lz(pts.size());
  std::size_t best_votes = 0;
  int best_orientation = -1;
  Eigen::Vector3d best_normal(0, 0, 1);
  double best_d = 0.0;
  for (std::size_t o = 0; o < search.orientations.size(); ++o) {
    const Eigen::Matrix3d r = search.orientations[o].cast<double>();
    for (std::size_t k = 0; k < pts.size(); ++k) {
      const Eigen::Vector3d q = r * pts[k];
      lx[k] = static_cast<float>(q.x());
      ly[k] = static_cast<float>(q.y());
      lz[k] = static_cast<float>(q.z());
    }
    HoughSpaceSettings sp;
    sp.rho_x_min = -search.max_rho_x;
    sp.rho_x_max = search.max_rho_x;
    sp.rho_y_min = -search.max_rho_y;
    sp.rho_y_max = search.max_rho_y;
    sp.angular_resolution = search.angular_resolution;
    sp.d_resolution = d_resolution;
    sp.d_min = -(radius + d_resolution);
    const int bins = static_cast<int>(std::ceil(2.0 * (radius + d_resolution) / d_resolution));
    sp.d_max = sp.d_min + bins * d_resolution;
    PlaneHoughSpace space(sp);
    space.vote(lx.data(), ly.data(), lz.data(), pts.size(), kernel);
    const HoughBin bin = space.maxBin();
    if (!bin.valid() || space.count(bin) <= best_votes) continue;
    best_votes = space.count(bin);
    best_orientation = static_cast<int>(o);
    best_normal = r.transpose() * space.normal(bin.rho_x_index, bin.rho_y_index).cast<double>();
    best_d = space.distanceBinCenter(bin.distance_index);
  }
  if (best_orientation < 0 || best_votes < 3) return out;

  // Refine: least squares on the bin's slab, then on bands that halve down to the threshold, so the
  // plane is the points' own and not the bin's quantised one.
  const Eigen::Matrix3f& frame = search.orientations[static_cast<std::size_t>(best_orientation)];
  Eigen::Vector3d normal = best_normal, point = best_normal * best_d;
  double band = 0.5 * d_resolution + radius * std::sin(0.5 * search.angular_resolution);
  std::vector<int> selected = within(pts, normal, point, band);
  for (int iteration = 0; iteration < 40; ++iteration) {
    const Fit f = fitPlane(pts, selected);
    if (!f.ok || !inCone(frame, f.normal, search)) break;  // keep the last plane inside the cones
    normal = f.normal;
    point = f.point;
    const bool last = band <= threshold;
    band = std::max(threshold, 0.5 * band);
    std::vector<int> next = within(pts, normal, point, band);
    if (last && next == selected) break;
    selected = std::move(next);
    if (selected.size() < 3) break;
  }
  const Eigen::Vector3d up = frame.row(2).transpose().cast<double>();
  if (normal.dot(up) < 0) normal = -normal;
  out.normal = normal;
  out.offset = -normal.dot(point + centroid);
  out.votes = best_votes;
  for (std::size_t k = 0; k < pts.size(); ++k)
    if (std::abs(normal.dot(pts[k] - point)) <= threshold) out.inliers.push_back(index[k]);
  out.found = out.inliers.size() >= 3;
  return out;
}

}  // namespace pcl_terrain
