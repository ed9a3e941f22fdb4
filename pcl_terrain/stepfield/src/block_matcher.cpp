#include <pcl_terrain/stepfield/block_matcher.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace pcl_terrain {

MotionPrior amountOfMotionPrior(double per_metre, double per_radian) {
  return [per_metre, per_radian](const PlanarPose& m) { return per_metre * m.distance() + per_radian * std::abs(m.yaw); };
}

MotionPrior predictedMotionPrior(const PlanarPose& predicted, double per_metre, double per_radian) {
  return [predicted, per_metre, per_radian](const PlanarPose& m) {
    return per_metre * std::hypot(m.x - predicted.x, m.y - predicted.y) +
           per_radian * std::abs(wrapAngle(m.yaw - predicted.yaw));
  };
}

Eigen::Vector2i rotateCell(int a, int b, int quarter_turns) {
  // Cell centres (a + 1/2, b + 1/2) turn by 90 deg about the grid origin: (u, v) -> (-v, u).
  for (int k = ((quarter_turns % 4) + 4) % 4; k > 0; --k) {
    const int t = a;
    a = -b - 1;
    b = t;
  }
  return {a, b};
}

PlanarPose poseFromPlacement(const GridPose& old_grid, const GridPose& new_grid, int rotation,
                             const Eigen::Vector2i& shift) {
  // A point with continuous new-grid index k' sits at old index Q k' + shift, Q the quarter turns:
  // p_old = R(theta_o) (off_o + cell shift + Q (R(-theta_n) p_new - off_n)).
  const int q = ((rotation % 4) + 4) % 4;
  Eigen::Vector2d off_n(new_grid.offset_x, new_grid.offset_y);
  for (int k = 0; k < q; ++k) off_n = Eigen::Vector2d(-off_n.y(), off_n.x());
  const Eigen::Vector2d uv = Eigen::Vector2d(old_grid.offset_x, old_grid.offset_y) + old_grid.cell * shift.cast<double>() - off_n;
  const Eigen::Vector2d t = old_grid.fromGrid(uv);
  return {t.x(), t.y(), wrapAngle(old_grid.theta + q * 0.5 * M_PI - new_grid.theta)};
}

BlockMatcher::BlockMatcher() : prior_(amountOfMotionPrior()) {}

void BlockMatcher::setMinOverlap(std::size_t n) {
  if (n == 0) throw std::invalid_argument("BlockMatcher: min overlap must be >= 1 block");
  min_overlap_ = n;
}

void BlockMatcher::setMinOverlapFraction(double f) {
  if (!(f >= 0.0 && f <= 1.0)) throw std::invalid_argument("BlockMatcher: min overlap fraction must be in [0, 1]");
  min_overlap_fraction_ = f;
}

void BlockMatcher::setPrior(MotionPrior prior) {
  if (!prior) throw std::invalid_argument("BlockMatcher: the motion prior must not be empty");
  prior_ = std::move(prior);
}

BlockMatch BlockMatcher::match(const std::vector<Block>& old_blocks, const GridPose& old_grid,
                               const std::vector<Block>& new_blocks, const GridPose& new_grid,
                               const PlanarPose& reference) const {
  BlockMatch best;
  best.margin = std::numeric_limits<double>::infinity();
  if (old_blocks.empty() || new_blocks.empty()) return best;
  const std::size_t need = std::max<std::size_t>(
      min_overlap_, static_cast<std::size_t>(std::ceil(min_overlap_fraction_ * std::min(old_blocks.size(), new_blocks.size()))));

  // Old heights on a dense array over their bounding box (NaN = no block): one lookup per pair.
  int a0 = old_blocks[0].a, a1 = a0, b0 = old_blocks[0].b, b1 = b0;
  for (const Block& o : old_blocks) {
    a0 = std::min(a0, o.a); a1 = std::max(a1, o.a);
    b0 = std::min(b0, o.b); b1 = std::max(b1, o.b);
  }
  const int na = a1 - a0 + 1, nb = b1 - b0 + 1;
  std::vector<double> dense(static_cast<std::size_t>(na) * nb, std::numeric_limits<double>::quiet_NaN());
  for (const Block& o : old_blocks) dense[static_cast<std::size_t>(o.b - b0) * na + (o.a - a0)] = o.height;

  const PlanarPose to_reference = reference.inverse();
  const double inf = std::numeric_limits<double>::infinity();
  double second = inf;
  std::vector<Eigen::Vector2i> cells(new_blocks.size());
  std::vector<double> diffs;
  diffs.reserve(new_blocks.size());
  for (int q = 0; q < 4; ++q) {
    int ra0 = std::numeric_limits<int>::max(), ra1 = std::numeric_limits<int>::min(), rb0 = ra0, rb1 = ra1;
    for (std::size_t i = 0; i < new_blocks.size(); ++i) {
      cells[i] = rotateCell(new_blocks[i].a, new_blocks[i].b, q);
      ra0 = std::min(ra0, cells[i].x()); ra1 = std::max(ra1, cells[i].x());
      rb0 = std::min(rb0, cells[i].y()); rb1 = std::max(rb1, cells[i].y());
    }
    for (int sb = b0 - rb1; sb <= b1 - rb0; ++sb) {
      const int ov_b = std::min(b1, rb1 + sb) - std::max(b0, rb0 + sb) + 1;
      for (int sa = a0 - ra1; sa <= a1 - ra0; ++sa) {
        // Bounding boxes overlapping by fewer cells than needed cannot hold enough pairs.
        const int ov_a = std::min(a1, ra1 + sa) - std::max(a0, ra0 + sa) + 1;
        if (static_cast<std::size_t>(ov_a) * static_cast<std::size_t>(ov_b) < need) continue;
        diffs.clear();
        double sum = 0.0;
        for (std::size_t i = 0; i < new_blocks.size(); ++i) {
          const int ia = cells[i].x() + sa - a0, ib = cells[i].y() + sb - b0;
          if (ia < 0 || ia >= na || ib < 0 || ib >= nb) continue;
          const double h = dense[static_cast<std::size_t>(ib) * na + ia];
          if (std::isnan(h)) continue;
          diffs.push_back(new_blocks[i].height - h);
          sum += diffs.back();
        }
        if (diffs.size() < need) continue;
        // (h_new - mean_new) - (h_old - mean_old) = d - mean(d), d = h_new - h_old.
        const double mean = sum / diffs.size();
        double abs_sum = 0.0;
        for (double d : diffs) abs_sum += std::abs(d - mean);
        const double score = abs_sum / diffs.size();
        const Eigen::Vector2i shift(sa, sb);
        const PlanarPose pose = poseFromPlacement(old_grid, new_grid, q, shift);
        const PlanarPose motion = to_reference.compose(pose);
        const double penalty = prior_(motion);
        if (!std::isfinite(penalty) || penalty < 0.0)
          throw std::runtime_error("BlockMatcher: the motion prior returned " + std::to_string(penalty) +
                                   " (must be finite and >= 0) for motion (" + std::to_string(motion.x) + ", " +
                                   std::to_string(motion.y) + ", " + std::to_string(motion.yaw) + ")");
        const double cost = score + penalty;
        ++best.placements;
        if (!best.valid || cost < best.cost) {
          if (best.valid) second = best.cost;
          best.valid = true;
          best.rotation = q;
          best.shift = shift;
          best.score = score;
          best.cost = cost;
          best.height_offset = -mean;
          best.overlap = diffs.size();
          best.pose = pose;
          best.motion = motion;
        } else if (cost < second) {
          second = cost;
        }
      }
    }
  }
  if (best.valid) best.margin = second - best.cost;
  return best;
}

}  // namespace pcl_terrain
