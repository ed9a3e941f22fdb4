/// \file block_feature_detector.cpp
/// \brief The pattern types over the blocks of a region (seed 003, III C).

#include <pcl_terrain/driving/block_feature_detector.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

namespace pcl_terrain {

namespace {

/// The usable blocks by (grid, a, b), and each block's indices along and across the direction of
/// travel.
class BlockLattice {
 public:
  BlockLattice(const std::vector<Block>& blocks, const std::vector<bool>& use) : blocks_(blocks) {
    for (std::size_t i = 0; i < blocks.size(); ++i)
      if (use[i]) index_[{blocks[i].grid, blocks[i].a, blocks[i].b}] = i;
  }
  /// Usable block at (grid, a, b), or -1.
  long at(int grid, int a, int b) const {
    const auto it = index_.find({grid, a, b});
    return it == index_.end() ? -1 : static_cast<long>(it->second);
  }
  /// True if the grid's u axis (index a) is the one closer to the robot's x.
  static bool uAlongTravel(const Block& b) {
    return std::abs(std::cos(b.theta)) >= std::abs(std::sin(b.theta));
  }
  /// Angle between the travel axis of the block's grid and x [deg], in [0, 45].
  static double travelAxisAngleDeg(const Block& b) {
    const double c = std::abs(std::cos(b.theta)), s = std::abs(std::sin(b.theta));
    return std::atan2(std::min(c, s), std::max(c, s)) * 180.0 / M_PI;
  }
  long along(std::size_t i) const { return uAlongTravel(blocks_[i]) ? blocks_[i].a : blocks_[i].b; }
  long across(std::size_t i) const {
    return uAlongTravel(blocks_[i]) ? blocks_[i].b : blocks_[i].a;
  }
  /// Usable block `d_along`, `d_across` steps from block i, or -1.
  long step(std::size_t i, int d_along, int d_across) const {
    const Block& b = blocks_[i];
    return uAlongTravel(b) ? at(b.grid, b.a + d_along, b.b + d_across)
                           : at(b.grid, b.a + d_across, b.b + d_along);
  }
  std::vector<double> neighbourHeights(std::size_t i) const {
    std::vector<double> h;
    for (int da = -1; da <= 1; ++da)
      for (int db = -1; db <= 1; ++db) {
        if (da == 0 && db == 0) continue;
        const long j = at(blocks_[i].grid, blocks_[i].a + da, blocks_[i].b + db);
        if (j >= 0) h.push_back(blocks_[j].height);
      }
    return h;
  }

 private:
  const std::vector<Block>& blocks_;
  std::map<std::tuple<int, int, int>, std::size_t> index_;
};

double meanHeight(const std::vector<Block>& blocks, const std::vector<std::size_t>& ids) {
  double s = 0.0;
  for (const std::size_t i : ids) s += blocks[i].height;
  return ids.empty() ? 0.0 : s / static_cast<double>(ids.size());
}

}  // namespace

BlockFeature BlockFeatureDetector::detect(const std::vector<Block>& blocks,
                                          const std::vector<bool>& use, double cell,
                                          const RobotFootprint& footprint) const {
  BlockFeature out;
  out.name = name;
  const BlockLattice lattice(blocks, use);
  std::vector<std::size_t> inside;
  for (std::size_t i = 0; i < blocks.size(); ++i)
    if (use[i] && region.contains(blocks[i].centre.x(), blocks[i].centre.y(), cell))
      inside.push_back(i);

  switch (pattern) {
    case BlockPattern::TallBlock:
    case BlockPattern::Hole:
      for (const std::size_t i : inside) {
        const std::vector<double> h = lattice.neighbourHeights(i);
        if (static_cast<int>(h.size()) < min_neighbours || h.empty()) continue;
        const bool hit = pattern == BlockPattern::TallBlock
                             ? blocks[i].height - *std::max_element(h.begin(), h.end()) >= min_rise
                             : *std::min_element(h.begin(), h.end()) - blocks[i].height >= min_rise;
        if (hit) out.blocks.push_back(i);
      }
      break;
    case BlockPattern::HighBlock:
      for (const std::size_t i : inside)
        if (blocks[i].height > min_height) out.blocks.push_back(i);
      break;
    case BlockPattern::Ridge:
    case BlockPattern::Rut: {
      // Lines along travel: (grid, across index) -> (along index, block) of the qualifying blocks.
      std::map<std::pair<int, long>, std::vector<std::pair<long, std::size_t>>> lines;
      for (const std::size_t i : inside) {
        if (BlockLattice::travelAxisAngleDeg(blocks[i]) > max_angle_deg) continue;
        const long l = lattice.step(i, 0, -1), r = lattice.step(i, 0, 1);
        if (l < 0 || r < 0) continue;
        const double hi = blocks[i].height, hl = blocks[l].height, hr = blocks[r].height;
        const bool hit = pattern == BlockPattern::Ridge ? hi - std::max(hl, hr) >= min_rise
                                                        : std::min(hl, hr) - hi >= min_rise;
        if (hit) lines[{blocks[i].grid, lattice.across(i)}].push_back({lattice.along(i), i});
      }
      for (auto& [key, cells] : lines) {
        std::sort(cells.begin(), cells.end());
        for (std::size_t s = 0; s < cells.size();) {
          std::size_t e = s + 1;
          while (e < cells.size() && cells[e].first == cells[e - 1].first + 1) ++e;
          if (static_cast<int>(e - s) >= min_length)
            for (std::size_t k = s; k < e; ++k) out.blocks.push_back(cells[k].second);
          s = e;
        }
      }
      break;
    }
    case BlockPattern::Gap: {
      // Lines along the gap's axis: (grid, other index) -> (position, block) of every usable block.
      const bool forward = axis == BlockAxis::Forward;
      std::map<std::pair<int, long>, std::vector<std::pair<long, std::size_t>>> lines;
      for (std::size_t i = 0; i < blocks.size(); ++i) {
        if (!use[i]) continue;
        const long pos = forward ? lattice.along(i) : lattice.across(i);
        const long line = forward ? lattice.across(i) : lattice.along(i);
        lines[{blocks[i].grid, line}].push_back({pos, i});
      }
      std::vector<bool> in_region(blocks.size(), false);
      for (const std::size_t i : inside) in_region[i] = true;
      for (auto& [key, cells] : lines) {
        std::sort(cells.begin(), cells.end());
        long last_high = -1;  // index into cells of the previous non-low block
        for (std::size_t k = 0; k < cells.size(); ++k) {
          if (blocks[cells[k].second].height < low_height) continue;
          if (last_high >= 0) {
            const std::size_t p = static_cast<std::size_t>(last_high);
            const long run = cells[k].first - cells[p].first - 1;
            const long low_blocks = static_cast<long>(k - p - 1);
            const bool ok = run >= std::max(1, min_cells) && run <= max_cells &&
                            (missing_is_low || low_blocks == run) && in_region[cells[p].second] &&
                            in_region[cells[k].second];
            if (ok)
              for (std::size_t q = p; q <= k; ++q) out.blocks.push_back(cells[q].second);
          }
          last_high = static_cast<long>(k);
        }
      }
      break;
    }
    case BlockPattern::StepUp:
    case BlockPattern::StepDown: {
      if (static_cast<int>(inside.size()) < std::max(1, min_blocks)) break;
      std::vector<std::size_t> under;
      const BlockRegion below = footprint.region();
      for (std::size_t i = 0; i < blocks.size(); ++i)
        if (use[i] && below.contains(blocks[i].centre.x(), blocks[i].centre.y(), cell))
          under.push_back(i);
      // Heights are above the robot's ground: with nothing observed under the robot that ground is
      // 0.
      const double step = meanHeight(blocks, inside) - meanHeight(blocks, under);
      if (pattern == BlockPattern::StepUp ? step >= min_step : -step >= min_step)
        out.blocks = inside;
      break;
    }
    case BlockPattern::Unobserved: {
      const double area = region.area();
      const double share =
          area > 0.0 ? std::clamp(1.0 - static_cast<double>(inside.size()) / area, 0.0, 1.0) : 1.0;
      out.present = share >= min_share;
      return out;  // missing blocks have no index to report
    }
  }
  std::sort(out.blocks.begin(), out.blocks.end());
  out.blocks.erase(std::unique(out.blocks.begin(), out.blocks.end()), out.blocks.end());
  out.present = !out.blocks.empty();
  return out;
}

}  // namespace pcl_terrain
