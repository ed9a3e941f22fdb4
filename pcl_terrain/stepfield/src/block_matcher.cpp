#include <pcl_terrain/stepfield/block_matcher.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace pcl_terrain {

MotionPrior amountOfMotionPrior(double per_metre, double per_radian) {
  return [per_metre, per_radian](const PlanarPose& m) {
    return per_metre * m.distance() + per_radian * std::abs(m.yaw);
  };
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
  const Eigen::Vector2d uv = Eigen::Vector2d(old_grid.offset_x, old_grid.offset_y) +
                             old_grid.cell * shift.cast<double>() - off_n;
  const Eigen::Vector2d t = old_grid.fromGrid(uv);
  return {t.x(), t.y(), wrapAngle(old_grid.theta + q * 0.5 * M_PI - new_grid.theta)};
}

namespace {

/// Heights of a model's blocks, indices turned by `quarter_turns`, on a dense array over their
/// bounding box (NaN = no block): one lookup per cell pair, rows contiguous along a.
struct DenseHeights {
  int a0 = 0, b0 = 0, na = 0, nb = 0;
  std::vector<double> heights;

  DenseHeights(const std::vector<Block>& blocks, int quarter_turns) {
    std::vector<Eigen::Vector2i> cells(blocks.size());
    int a1 = std::numeric_limits<int>::min(), b1 = a1;
    a0 = b0 = std::numeric_limits<int>::max();
    for (std::size_t i = 0; i < blocks.size(); ++i) {
      cells[i] = rotateCell(blocks[i].a, blocks[i].b, quarter_turns);
      a0 = std::min(a0, cells[i].x());
      a1 = std::max(a1, cells[i].x());
      b0 = std::min(b0, cells[i].y());
      b1 = std::max(b1, cells[i].y());
    }
    na = a1 - a0 + 1;
    nb = b1 - b0 + 1;
    heights.assign(static_cast<std::size_t>(na) * nb, std::numeric_limits<double>::quiet_NaN());
    for (std::size_t i = 0; i < blocks.size(); ++i)
      heights[static_cast<std::size_t>(cells[i].y() - b0) * na + (cells[i].x() - a0)] =
          blocks[i].height;
  }
  /// First cell of row b (b in [b0, b0 + nb)).
  const double* row(int b) const { return heights.data() + static_cast<std::size_t>(b - b0) * na; }
};

}  // namespace

BlockMatcher::BlockMatcher() : prior_(amountOfMotionPrior()) {}

void BlockMatcher::setMinOverlap(std::size_t n) {
  if (n == 0) throw std::invalid_argument("BlockMatcher: min overlap must be >= 1 block");
  min_overlap_ = n;
}

void BlockMatcher::setMinOverlapFraction(double f) {
  if (!(f >= 0.0 && f <= 1.0))
    throw std::invalid_argument("BlockMatcher: min overlap fraction must be in [0, 1]");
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
      min_overlap_, static_cast<std::size_t>(std::ceil(
                        min_overlap_fraction_ * std::min(old_blocks.size(), new_blocks.size()))));

  const DenseHeights old_dense(old_blocks, 0);
  const PlanarPose to_reference = reference.inverse();
  double second = std::numeric_limits<double>::infinity();
  // A placement pairs at most min(old, new) blocks, but the loop writes one slot per box cell.
  std::vector<double> diffs;
  for (int q = 0; q < 4; ++q) {
    const DenseHeights new_dense(new_blocks, q);
    const DenseHeights& o = old_dense;
    const DenseHeights& n = new_dense;
    diffs.resize(static_cast<std::size_t>(std::min(o.na, n.na)) * std::min(o.nb, n.nb) + 1);
    // Shift (sa, sb) puts new cell (a, b) on old cell (a + sa, b + sb): every shift whose boxes
    // meet.
    for (int sb = o.b0 - (n.b0 + n.nb - 1); sb <= o.b0 + o.nb - 1 - n.b0; ++sb) {
      const int lo_b = std::max(o.b0, n.b0 + sb), hi_b = std::min(o.b0 + o.nb, n.b0 + n.nb + sb);
      for (int sa = o.a0 - (n.a0 + n.na - 1); sa <= o.a0 + o.na - 1 - n.a0; ++sa) {
        const int lo_a = std::max(o.a0, n.a0 + sa), hi_a = std::min(o.a0 + o.na, n.a0 + n.na + sa);
        // Boxes meeting in fewer cells than needed cannot hold enough pairs.
        if (static_cast<std::size_t>(hi_a - lo_a) * static_cast<std::size_t>(hi_b - lo_b) < need)
          continue;
        // Branch-free: every difference is written, only those of two blocks (not NaN) are kept.
        std::size_t count = 0;
        double sum = 0.0;
        for (int bb = lo_b; bb < hi_b; ++bb) {
          const double* oh = o.row(bb) + (lo_a - o.a0);
          const double* nh = n.row(bb - sb) + (lo_a - sa - n.a0);
          for (int k = 0; k < hi_a - lo_a; ++k) {
            const double d = nh[k] - oh[k];
            const bool pair = d == d;
            diffs[count] = d;
            count += pair;
            sum += pair ? d : 0.0;
          }
        }
        if (count < need) continue;
        // (h_new - mean_new) - (h_old - mean_old) = d - mean(d), d = h_new - h_old.
        const double mean = sum / count;
        double abs_sum = 0.0;
        for (std::size_t k = 0; k < count; ++k) abs_sum += std::abs(diffs[k] - mean);
        const double score = abs_sum / count;
        ++best.placements;
        // The penalty is >= 0: a score no better than the second best cost changes neither.
        if (best.valid && score >= second) continue;
        const Eigen::Vector2i shift(sa, sb);
        const PlanarPose pose = poseFromPlacement(old_grid, new_grid, q, shift);
        const PlanarPose motion = to_reference.compose(pose);
        const double penalty = prior_(motion);
        if (!std::isfinite(penalty) || penalty < 0.0)
          throw std::runtime_error(
              "BlockMatcher: the motion prior returned " + std::to_string(penalty) +
              " (must be finite and >= 0) for motion (" + std::to_string(motion.x) + ", " +
              std::to_string(motion.y) + ", " + std::to_string(motion.yaw) + ")");
        const double cost = score + penalty;
        if (!best.valid || cost < best.cost) {
          if (best.valid) second = best.cost;
          best.valid = true;
          best.rotation = q;
          best.shift = shift;
          best.score = score;
          best.cost = cost;
          best.height_offset = -mean;
          best.overlap = count;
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
