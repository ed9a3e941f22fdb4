#pragma once
/// \file masked_sobel.h
/// \brief Sobel edges on a Heightfield that never invent an edge at an unobserved cell.

#include <pcl_terrain/stepfield/heightfield.h>

#include <cstdint>
#include <vector>

namespace pcl_terrain {

/// \brief Edge image over the cells of a Heightfield (same cols, rows and indexing).
struct EdgeImage {
  int cols = 0;                 ///< \brief cells along x
  int rows = 0;                 ///< \brief cells along y
  std::vector<float> strength;  ///< \brief edge strength per cell [m of height step]; 0 where none
  std::vector<float>
      direction;  ///< \brief gradient direction per cell [rad] from +x (uphill), 0 where none
  std::vector<std::uint8_t> edge;  ///< \brief 1 where strength >= threshold
  std::vector<int> edge_cells;     ///< \brief linear indices of the edge cells, ascending
};

/// \brief The seed's "modified Sobel edge detector that ignores areas with no data".
///
/// An unobserved neighbour takes the centre cell's own height, so it adds no gradient: an edge
/// can only come from a height difference between two observed cells, never from an
/// observed/unobserved (occlusion) boundary. Unobserved cells are never edges.
/// Strength is |G| / 4 with the usual 3x3 Sobel G, so a clean step of height h between
/// observed cells gives strength h [m] on the cells either side of it.
class MaskedSobel {
 public:
  /// \brief Minimum strength of an edge cell [m]; throws std::invalid_argument unless finite and >=
  /// 0.
  void setThreshold(double threshold);
  /// \brief Minimum strength of an edge cell [m] (default 0.025: half the lowest 50 mm step).
  double getThreshold() const { return threshold_; }
  /// \brief Height statistic the edges are computed on (default Max: a vertical occupancy grid).
  void setStatistic(CellStatistic s) { statistic_ = s; }
  /// \brief Height statistic the edges are computed on.
  CellStatistic getStatistic() const { return statistic_; }

  /// \brief Compute the edge image; an empty heightfield gives an empty image and false
  /// (PCL_ERROR).
  bool compute(const Heightfield& field, EdgeImage& edges) const;

 private:
  double threshold_ = 0.025;
  CellStatistic statistic_ = CellStatistic::Max;
};

}  // namespace pcl_terrain
