#include <pcl_terrain/stepfield/grid_radon_transform.h>

#include <pcl_terrain/stepfield/grid_pose.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pcl_terrain {

GridRadonTransform::GridRadonTransform(double cell, double step, double theta_step)
    : cell_(cell), step_(step), theta_step_(theta_step) {
  if (!(cell > 0.0) || !(step > 0.0) || !(theta_step > 0.0) || !std::isfinite(cell) ||
      !std::isfinite(step) || !std::isfinite(theta_step))
    throw std::invalid_argument(
        "GridRadonTransform: cell [m], step [m] and theta step [rad] must be > 0");
  const double ratio = cell / step;
  if (std::abs(ratio - std::round(ratio)) > 1e-6 * ratio || std::round(ratio) < 1.0)
    throw std::invalid_argument(
        "GridRadonTransform: the grid cell must be a whole multiple of the heightfield step");
  num_offsets_ = static_cast<int>(std::round(ratio));
  num_theta_ = static_cast<int>(std::floor(0.5 * M_PI / theta_step + 1e-9));
  if (num_theta_ < 1)
    throw std::invalid_argument("GridRadonTransform: theta step larger than 90 deg");
  for (int it = 0; it < num_theta_; ++it) {
    cos_.push_back(static_cast<float>(std::cos(theta(it))));
    sin_.push_back(static_cast<float>(std::sin(theta(it))));
  }
  binner_ = OffsetBinner(cell_, step_, num_offsets_);
  rows_.assign(static_cast<std::size_t>(num_theta_) * num_offsets_, 0u);
  cols_.assign(rows_.size(), 0u);
}

Eigen::Vector2d GridRadonTransform::wrapped(const Eigen::Vector2f& p, int it) const {
  const Eigen::Vector2f r = rotated(p, it);
  return {wrapPositive(r.x(), cell_), wrapPositive(r.y(), cell_)};
}

namespace {
// Fast bins of x and y of every point at one angle (-1 where only the reference can tell), in a
// loop without branches or calls that the compiler turns into SIMD. The binner is a local copy:
// the int outputs could otherwise alias its members and keep the loop scalar. An AVX2 clone
// (4 doubles a vector, chosen at load time where the CPU has it) halves the SSE2 baseline's work;
// neither uses FMA, so both give the same bits.
__attribute__((target_clones("avx2", "default"))) void fastBins(const OffsetBinner& shared, float c,
                                                                float s, const float* px,
                                                                const float* py, std::size_t n,
                                                                int* bx, int* by) {
  const OffsetBinner binner = shared;
  for (std::size_t k = 0; k < n; ++k) {
    // The same float expressions as rotated(), in the same order: the votes stay bit-identical.
    const float x = c * px[k] + s * py[k];
    const float y = -s * px[k] + c * py[k];
    bx[k] = binner.fastBin(x);
    by[k] = binner.fastBin(y);
  }
}
}  // namespace

void GridRadonTransform::compute(const std::vector<Eigen::Vector2f>& points) {
  points_ = points;
  std::fill(rows_.begin(), rows_.end(), 0u);
  std::fill(cols_.begin(), cols_.end(), 0u);
  const std::size_t n = points_.size();
  // Coordinates apart (for SIMD) in buffers kept across calls, and |x|, |y| <= |p.x| + |p.y| at
  // every angle; the float rounding of x and y adds 2^-22 at most.
  xs_.resize(n);
  ys_.resize(n);
  bin_x_.resize(n);
  bin_y_.resize(n);
  double bound = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    xs_[k] = points_[k].x();
    ys_[k] = points_[k].y();
    const double a = std::abs(double(xs_[k])) + std::abs(double(ys_[k]));
    if (!(a <= bound)) bound = a;  // a NaN stays and turns the fast bins off
  }
  const bool fast = binner_.setBound(1.001 * bound);
  for (int it = 0; it < num_theta_; ++it) {
    std::uint32_t* row = rows_.data() + static_cast<std::size_t>(it) * num_offsets_;
    std::uint32_t* col = cols_.data() + static_cast<std::size_t>(it) * num_offsets_;
    if (fast)
      fastBins(binner_, cos_[it], sin_[it], xs_.data(), ys_.data(), n, bin_x_.data(),
               bin_y_.data());
    else {
      std::fill(bin_x_.begin(), bin_x_.end(), -1);
      std::fill(bin_y_.begin(), bin_y_.end(), -1);
    }
    for (std::size_t k = 0; k < n; ++k) {
      int bx = bin_x_[k], by = bin_y_[k];
      if (bx < 0 || by < 0) {
        const Eigen::Vector2f r = rotated(points_[k], it);
        if (bx < 0) bx = binner_.exactBin(r.x());
        if (by < 0) by = binner_.exactBin(r.y());
      }
      ++row[bx];
      ++col[by];
    }
  }
}

std::vector<std::uint32_t> GridRadonTransform::slice(int it) const {
  std::vector<std::uint32_t> s(static_cast<std::size_t>(num_offsets_) * num_offsets_);
  for (int ix = 0; ix < num_offsets_; ++ix)
    for (int iy = 0; iy < num_offsets_; ++iy) s[ix * num_offsets_ + iy] = count(it, ix, iy);
  return s;
}

std::vector<std::uint32_t> GridRadonTransform::accumulator() const {
  std::vector<std::uint32_t> a;
  a.reserve(static_cast<std::size_t>(num_theta_) * num_offsets_ * num_offsets_);
  for (int it = 0; it < num_theta_; ++it) {
    const std::vector<std::uint32_t> s = slice(it);
    a.insert(a.end(), s.begin(), s.end());
  }
  return a;
}

GridRadonPeak GridRadonTransform::peak() const {
  GridRadonPeak best;
  for (int it = 0; it < num_theta_; ++it) {
    // The slice maximum is the sum of the two marginal maxima.
    const std::uint32_t* row = rows_.data() + static_cast<std::size_t>(it) * num_offsets_;
    const std::uint32_t* col = cols_.data() + static_cast<std::size_t>(it) * num_offsets_;
    const int ix = static_cast<int>(std::max_element(row, row + num_offsets_) - row);
    const int iy = static_cast<int>(std::max_element(col, col + num_offsets_) - col);
    const std::uint32_t v = row[ix] + col[iy];
    if (v > best.votes) best = {it, ix, iy, v};
  }
  return best;
}

std::vector<int> GridRadonTransform::voters(int it, int ix, int iy) const {
  // Recomputed from the stored points rather than kept as 2 x 90 x 15 lists: the same answer
  // at a fraction of the memory traffic of the voting loop.
  std::vector<int> ids;
  if (it < 0 || it >= num_theta_) return ids;
  for (std::size_t k = 0; k < points_.size(); ++k) {
    const Eigen::Vector2i b = bins(points_[k], it);
    if (b.x() == ix || b.y() == iy) ids.push_back(static_cast<int>(k));
  }
  return ids;
}

}  // namespace pcl_terrain
