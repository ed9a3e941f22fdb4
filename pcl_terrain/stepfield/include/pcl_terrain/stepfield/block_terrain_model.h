#pragma once
/// \file block_terrain_model.h
/// \brief Blocks of a stepfield: a found grid overlaid on the heightfield (seed 003, III B, Fig.
/// 6).

#include <pcl_terrain/stepfield/grid_pose.h>
#include <pcl_terrain/stepfield/heightfield.h>

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace pcl_terrain {

/// \brief One block of the terrain model, in the heightfield's (robot) frame.
struct Block {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  ///< \brief cell centre (x, y) [m]
  double height = 0.0;      ///< \brief centre-weighted mean height [m], in the heightfield's z
  double theta = 0.0;       ///< \brief orientation of the grid [rad]
  double cell = 0.0;        ///< \brief side of the block [m]
  std::size_t support = 0;  ///< \brief observed heightfield cells inside the block
  double spread = 0.0;      ///< \brief centre-weighted standard deviation of the cell heights [m]
  int grid = 0;             ///< \brief index of the grid the block belongs to
  int a = 0;                ///< \brief grid cell index along the grid's u axis
  int b = 0;                ///< \brief grid cell index along the grid's v axis
};

/// \brief Per grid cell a weighted mean of the heightfield heights, weights biased to the centre.
///
/// The weight of a heightfield cell at fractional position (fu, fv) in [0,1)^2 of its block is
/// w(fu) w(fv), w(f) = e + (1 - e)(1 - |2f - 1|) with e = getEdgeWeight(): 1 at the centre, e at
/// the border. This damps the points of neighbouring blocks that a slightly skewed grid puts
/// inside a cell. Cells with too few observed heightfield cells or too much spread are dropped.
class BlockTerrainModel {
 public:
  /// \brief Fewest observed heightfield cells a block needs (default 40 of 225 at 6 mm / 90 mm).
  void setMinSupport(std::size_t n) { min_support_ = n; }
  /// \brief Fewest observed heightfield cells a block needs.
  std::size_t getMinSupport() const { return min_support_; }
  /// \brief Fewest centre weight a block needs, as a fraction of a fully observed block's (default
  /// 0.25); throws outside [0, 1]. Rejects cells seen only along a border, such as the visible
  /// front face of a post whose top is out of view: many cells, but none near the centre.
  void setMinWeightFraction(double f);
  /// \brief Fewest centre weight a block needs, as a fraction of a fully observed block's.
  double getMinWeightFraction() const { return min_weight_fraction_; }
  /// \brief Largest weighted height spread of a block [m] (default 0.03); throws unless finite and
  /// >= 0.
  void setMaxSpread(double spread);
  /// \brief Largest weighted height spread of a block [m].
  double getMaxSpread() const { return max_spread_; }
  /// \brief Border weight e in [0, 1] (default 0: a tent); throws outside [0, 1].
  void setEdgeWeight(double e);
  /// \brief Border weight e.
  double getEdgeWeight() const { return edge_weight_; }
  /// \brief Heightfield statistic averaged (default Mean: unbiased under range noise).
  void setStatistic(CellStatistic s) { statistic_ = s; }
  /// \brief Heightfield statistic averaged.
  CellStatistic getStatistic() const { return statistic_; }

  /// \brief Blocks of grid `grid` (pose in the heightfield's input frame) over the heightfield
  /// cells whose label equals `label` (all observed cells if labels is null). Appends to blocks,
  /// sorted by (a, b); returns the number appended. An empty heightfield gives 0.
  std::size_t compute(const Heightfield& field, const GridPose& grid,
                      const std::vector<int>* labels, int label, std::vector<Block>& blocks) const;

 private:
  std::size_t min_support_ = 40;
  double max_spread_ = 0.03;
  double min_weight_fraction_ = 0.25;
  double edge_weight_ = 0.0;
  CellStatistic statistic_ = CellStatistic::Mean;
};

}  // namespace pcl_terrain
