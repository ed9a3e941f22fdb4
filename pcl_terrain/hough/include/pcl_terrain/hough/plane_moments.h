#pragma once
/// \file plane_moments.h
/// \brief Internal (namespace detail, not API): first and second moments of a point set and the
/// least-squares plane they give, shared by the classifier's refinement (hough_decision.cpp) and
/// the ground cells.

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace pcl_terrain::detail {

/// \brief Sums of 1, x, y, z and their products, accumulated in one pass (double: coordinates of a
/// few metres squared and summed over 10^5 points keep ~10 significant digits).
struct Moments {
  double n = 0, x = 0, y = 0, z = 0, xx = 0, xy = 0, xz = 0, yy = 0, yz = 0, zz = 0;
  /// \brief Adds one point [m].
  void add(double px, double py, double pz) {
    n += 1;
    x += px;
    y += py;
    z += pz;
    xx += px * px;
    xy += px * py;
    xz += px * pz;
    yy += py * py;
    yz += py * pz;
    zz += pz * pz;
  }
  /// \brief Mean of the points [m].
  Eigen::Vector3d mean() const { return Eigen::Vector3d(x, y, z) / n; }
  /// \brief Covariance of the points [m^2].
  Eigen::Matrix3d covariance() const {
    const Eigen::Vector3d c = mean();
    Eigen::Matrix3d cov;
    cov(0, 0) = xx / n - c.x() * c.x();
    cov(0, 1) = cov(1, 0) = xy / n - c.x() * c.y();
    cov(0, 2) = cov(2, 0) = xz / n - c.x() * c.z();
    cov(1, 1) = yy / n - c.y() * c.y();
    cov(1, 2) = cov(2, 1) = yz / n - c.y() * c.z();
    cov(2, 2) = zz / n - c.z() * c.z();
    return cov;
  }
};

/// \brief The least-squares plane of a point set: unit normal (z >= 0), the mean it passes through,
/// and the rms distance of the points from it.
struct MomentPlane {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  ///< \brief unit normal, pointing up
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();     ///< \brief a point of the plane [m]
  double rms = 0.0;  ///< \brief rms distance of the points from it [m]
};

/// \brief Fits the plane through the moments (smallest eigenvector of the covariance). False for
/// fewer than 3 points or a vertical plane (normal z below min_normal_z).
inline bool fitMomentPlane(const Moments& m, MomentPlane& plane, double min_normal_z = 1e-6) {
  if (m.n < 3) return false;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(m.covariance());
  Eigen::Vector3d n = solver.eigenvectors().col(0);
  if (n.z() < 0) n = -n;
  if (!(n.z() > min_normal_z)) return false;
  plane.normal = n;
  plane.mean = m.mean();
  plane.rms = std::sqrt(std::max(0.0, solver.eigenvalues()(0)));
  return true;
}

}  // namespace pcl_terrain::detail
