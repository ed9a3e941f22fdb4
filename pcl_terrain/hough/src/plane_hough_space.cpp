#include "pcl_terrain/hough/plane_hough_space.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace pcl_terrain {

Eigen::Vector3f planeNormal(float rho_x, float rho_y) {
  const float sx = std::sin(rho_x), cx = std::cos(rho_x);
  const float sy = std::sin(rho_y), cy = std::cos(rho_y);
  const float nx = sx * cy, ny = cx * sy, nz = cx * cy;
  const float len = std::sqrt(nx * nx + ny * ny + nz * nz);
  return {nx / len, ny / len, nz / len};
}

namespace {
std::vector<double> angleSamples(double lo, double hi, double step) {
  std::vector<double> samples;
  const long first = static_cast<long>(std::ceil(lo / step - 1e-9));
  const long last = static_cast<long>(std::floor(hi / step + 1e-9));
  for (long k = first; k <= last; ++k) samples.push_back(static_cast<double>(k) * step);
  return samples;
}

int nearestSample(const std::vector<double>& samples, double angle, double step) {
  if (samples.empty() || !std::isfinite(angle)) return -1;
  const long k = std::lround((angle - samples.front()) / step);
  if (k < 0 || k >= static_cast<long>(samples.size())) return -1;
  return std::abs(samples[k] - angle) <= 0.5 * step + 1e-9 ? static_cast<int>(k) : -1;
}
}  // namespace

PlaneHoughSpace::PlaneHoughSpace(const HoughSpaceSettings& parameters) : parameters_(parameters) {
  parameters_.validate();
  const double res = parameters_.angular_resolution;
  rho_x_ = angleSamples(parameters_.rho_x_min, parameters_.rho_x_max, res);
  rho_y_ = angleSamples(parameters_.rho_y_min, parameters_.rho_y_max, res);
  num_distance_bins_ = static_cast<int>(
      std::ceil((parameters_.d_max - parameters_.d_min) / parameters_.d_resolution - 1e-9));

  const std::size_t pairs = numAnglePairs();
  const std::size_t padded = (pairs + kVoteLanes - 1) / kVoteLanes * kVoteLanes;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  normal_x_.assign(padded, nan);
  normal_y_.assign(padded, nan);
  normal_z_.assign(padded, nan);
  rho_x_f_.assign(padded, nan);
  rho_y_f_.assign(padded, nan);
  for (int iy = 0; iy < numRhoY(); ++iy) {
    for (int ix = 0; ix < numRhoX(); ++ix) {
      const std::size_t k = anglePairIndex(ix, iy);
      rho_x_f_[k] = static_cast<float>(rho_x_[ix]);
      rho_y_f_[k] = static_cast<float>(rho_y_[iy]);
      const Eigen::Vector3f n = planeNormal(rho_x_f_[k], rho_y_f_[k]);
      normal_x_[k] = n.x();
      normal_y_[k] = n.y();
      normal_z_[k] = n.z();
    }
  }
  bindGeometry();
  geometry_.num_pairs = pairs;
  geometry_.padded_pairs = padded;
  geometry_.d_min = static_cast<float>(parameters_.d_min);
  geometry_.inv_d_resolution = static_cast<float>(1.0 / parameters_.d_resolution);
  geometry_.num_distance_bins = num_distance_bins_;
  counts_.assign(pairs * num_distance_bins_, 0u);
}

PlaneHoughSpace::PlaneHoughSpace(const PlaneHoughSpace& other)
    : parameters_(other.parameters_),
      rho_x_(other.rho_x_),
      rho_y_(other.rho_y_),
      num_distance_bins_(other.num_distance_bins_),
      normal_x_(other.normal_x_),
      normal_y_(other.normal_y_),
      normal_z_(other.normal_z_),
      rho_x_f_(other.rho_x_f_),
      rho_y_f_(other.rho_y_f_),
      geometry_(other.geometry_),
      counts_(other.counts_) {
  bindGeometry();
}

PlaneHoughSpace& PlaneHoughSpace::operator=(const PlaneHoughSpace& other) {
  parameters_ = other.parameters_;
  rho_x_ = other.rho_x_;
  rho_y_ = other.rho_y_;
  num_distance_bins_ = other.num_distance_bins_;
  normal_x_ = other.normal_x_;
  normal_y_ = other.normal_y_;
  normal_z_ = other.normal_z_;
  rho_x_f_ = other.rho_x_f_;
  rho_y_f_ = other.rho_y_f_;
  geometry_ = other.geometry_;
  counts_ = other.counts_;
  bindGeometry();
  return *this;
}

void PlaneHoughSpace::bindGeometry() {
  geometry_.normal_x = normal_x_.data();
  geometry_.normal_y = normal_y_.data();
  geometry_.normal_z = normal_z_.data();
  geometry_.rho_x = rho_x_f_.data();
  geometry_.rho_y = rho_y_f_.data();
}

int PlaneHoughSpace::rhoXIndex(double angle) const {
  return nearestSample(rho_x_, angle, parameters_.angular_resolution);
}

int PlaneHoughSpace::rhoYIndex(double angle) const {
  return nearestSample(rho_y_, angle, parameters_.angular_resolution);
}

int PlaneHoughSpace::distanceBin(float d) const {
  const float b = std::floor((d - geometry_.d_min) * geometry_.inv_d_resolution);
  if (!(b >= 0.f) || b >= static_cast<float>(num_distance_bins_)) return -1;
  return static_cast<int>(b);
}

HoughBin PlaneHoughSpace::binOf(std::size_t linear) const {
  HoughBin b;
  b.distance_index = static_cast<int>(linear % num_distance_bins_);
  const std::size_t pair = linear / num_distance_bins_;
  b.rho_x_index = static_cast<int>(pair % rho_x_.size());
  b.rho_y_index = static_cast<int>(pair / rho_x_.size());
  return b;
}

Eigen::Vector3f PlaneHoughSpace::normal(int ix, int iy) const {
  const std::size_t k = anglePairIndex(ix, iy);
  return {normal_x_[k], normal_y_[k], normal_z_[k]};
}

void PlaneHoughSpace::reset() {
  std::fill(counts_.begin(), counts_.end(), 0u);
}

void PlaneHoughSpace::vote(const float* x, const float* y, const float* z, std::size_t n,
                           VoteKernel kernel) {
  if (n == 0) return;
  detail::vote(kernel, geometry_, VotePoints{x, y, z, n}, counts_.data());
}

HoughBin PlaneHoughSpace::maxBin() const {
  const auto it = std::max_element(counts_.begin(), counts_.end());
  if (it == counts_.end() || *it == 0) return {};
  return binOf(static_cast<std::size_t>(it - counts_.begin()));
}

std::size_t PlaneHoughSpace::binsAbove(double fraction) const {
  const HoughBin top = maxBin();
  if (!top.valid()) return 0;
  const double threshold = fraction * count(top);
  return static_cast<std::size_t>(std::count_if(
      counts_.begin(), counts_.end(), [threshold](std::uint32_t c) { return c > threshold; }));
}

std::uint64_t PlaneHoughSpace::totalVotes() const {
  return std::accumulate(counts_.begin(), counts_.end(), std::uint64_t{0});
}

}  // namespace pcl_terrain
