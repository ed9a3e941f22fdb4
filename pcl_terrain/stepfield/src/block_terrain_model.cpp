#include <pcl_terrain/stepfield/block_terrain_model.h>
#include <pcl_terrain/stepfield/grid_frame.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <utility>

namespace pcl_terrain {

void BlockTerrainModel::setMaxSpread(double spread) {
  if (!std::isfinite(spread) || spread < 0.0)
    throw std::invalid_argument("BlockTerrainModel: max spread must be finite and >= 0 [m]");
  max_spread_ = spread;
}

void BlockTerrainModel::setMinWeightFraction(double f) {
  if (!(f >= 0.0 && f <= 1.0))
    throw std::invalid_argument("BlockTerrainModel: min weight fraction must be in [0, 1]");
  min_weight_fraction_ = f;
}

void BlockTerrainModel::setEdgeWeight(double e) {
  if (!(e >= 0.0 && e <= 1.0))
    throw std::invalid_argument("BlockTerrainModel: edge weight must be in [0, 1]");
  edge_weight_ = e;
}

std::size_t BlockTerrainModel::compute(const Heightfield& field, const GridPose& grid,
                                       const std::vector<int>* labels, int label,
                                       std::vector<Block>& blocks) const {
  if (field.empty()) return 0;
  struct Sums {
    double w = 0, wh = 0, whh = 0;
    std::size_t n = 0;
  };
  std::map<std::pair<int, int>, Sums> cells;
  const std::vector<float>& h = field.heights(statistic_);
  auto weight = [this](double f) {
    return edge_weight_ + (1.0 - edge_weight_) * (1.0 - std::abs(2.0 * f - 1.0));
  };
  const GridFrame frame(grid);
  Sums* last = nullptr;
  int last_a = 0, last_b = 0;
  for (int iy = 0; iy < field.rows(); ++iy) {
    for (int ix = 0; ix < field.cols(); ++ix) {
      const std::size_t c = field.index(ix, iy);
      if (!field.observed(c) || (labels && (*labels)[c] != label)) continue;
      const Eigen::Vector2d uv = frame.toGrid(field.cellCentre(ix, iy));
      const double fu = (uv.x() - grid.offset_x) / grid.cell,
                   fv = (uv.y() - grid.offset_y) / grid.cell;
      const int a = static_cast<int>(std::floor(fu)), b = static_cast<int>(std::floor(fv));
      const double w = weight(fu - a) * weight(fv - b);
      // Cells along a row mostly fall in the block before them: the map is searched only on a
      // change of block (map entries do not move, so the pointer stays valid).
      if (!last || a != last_a || b != last_b) {
        last = &cells[{a, b}];
        last_a = a;
        last_b = b;
      }
      Sums& s = *last;
      s.w += w;
      s.wh += w * h[c];
      s.whh += w * h[c] * h[c];
      ++s.n;
    }
  }
  // Weight of a fully observed block: cells per block times the mean weight per axis, squared.
  const double per_axis = grid.cell / field.getResolution();
  const double mean_w = edge_weight_ + (1.0 - edge_weight_) * 0.5;
  const double full_weight = per_axis * per_axis * mean_w * mean_w;
  std::size_t added = 0;
  for (const auto& kv : cells) {
    const Sums& s = kv.second;
    if (s.n < min_support_ || s.w <= 0.0 || s.w < min_weight_fraction_ * full_weight) continue;
    const double mean = s.wh / s.w;
    const double spread = std::sqrt(std::max(0.0, s.whh / s.w - mean * mean));
    if (spread > max_spread_) continue;
    Block blk;
    blk.a = kv.first.first;
    blk.b = kv.first.second;
    blk.centre = grid.cellCentre(blk.a, blk.b);
    blk.height = mean;
    blk.theta = grid.theta;
    blk.cell = grid.cell;
    blk.support = s.n;
    blk.spread = spread;
    blk.grid = label;
    blocks.push_back(blk);
    ++added;
  }
  return added;
}

}  // namespace pcl_terrain
