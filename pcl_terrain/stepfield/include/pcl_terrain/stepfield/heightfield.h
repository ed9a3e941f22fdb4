#pragma once
/// \file heightfield.h
/// \brief A 2.5-D grid (vertical occupancy grid) over the ground plane (seed 003, section III A).

#include <pcl/point_cloud.h>
#include <pcl/types.h>

#include <Eigen/Core>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace pcl_terrain {

/// \brief Which per-cell height a consumer reads from a Heightfield.
/// Max: highest point (vertical occupancy); Mean: average; Min: lowest; MidRange: (max + min) / 2,
/// which puts a cell holding a vertical face halfway up it, so a step's edge centres on the face.
enum class CellStatistic { Max, Mean, Min, MidRange };

/// \brief Square-cell height grid built from a levelled cloud.
///
/// Input frame: levelled robot frame (x forward, y left, z up) [m]; z is taken as the height.
/// Cell (ix, iy) covers [origin_x + ix*res, origin_x + (ix+1)*res) x [origin_y + iy*res, ...);
/// ix runs along x (columns), iy along y (rows); storage is row-major, index = iy*cols + ix.
class Heightfield {
 public:
  using Ptr = std::shared_ptr<Heightfield>;
  using ConstPtr = std::shared_ptr<const Heightfield>;

  /// \brief Cell side [m]; throws std::invalid_argument unless finite and > 0.
  void setResolution(double resolution);
  /// \brief Cell side [m] (default 0.006, the seed's 6 mm).
  double getResolution() const { return resolution_; }

  /// \brief Fix the covered rectangle: lower-left corner (origin_x, origin_y) [m], size [m].
  /// Throws std::invalid_argument for non-finite values or a non-positive size.
  void setExtent(double origin_x, double origin_y, double size_x, double size_y);
  /// \brief Fit the rectangle to the bounding box of the input points on each compute() (default).
  void setAutoExtent() { auto_extent_ = true; }
  /// \brief True if the rectangle is refitted to the data on each compute().
  bool getAutoExtent() const { return auto_extent_; }
  /// \brief Largest number of cells compute() will allocate (guards against stray far points).
  void setMaxCells(std::size_t max_cells) { max_cells_ = max_cells; }
  /// \brief Largest number of cells compute() will allocate (default 4 M = 12 m x 12 m at 6 mm).
  std::size_t getMaxCells() const { return max_cells_; }

  /// \brief Bin the finite points of cloud (restricted to indices if given) into the grid.
  /// Returns false with PCL_ERROR and an empty grid if no finite point falls in the extent
  /// or the grid would exceed getMaxCells().
  template <typename PointT>
  bool compute(const pcl::PointCloud<PointT>& cloud, const pcl::Indices* indices = nullptr);

  /// \brief Empty the grid (0 x 0) and forget the point-to-cell map.
  void clear();

  /// \brief Number of columns (cells along x).
  int cols() const { return cols_; }
  /// \brief Number of rows (cells along y).
  int rows() const { return rows_; }
  /// \brief Number of cells (cols * rows).
  std::size_t size() const { return count_.size(); }
  /// \brief True if the grid has no cells.
  bool empty() const { return count_.empty(); }
  /// \brief x of the lower-left corner [m].
  double originX() const { return origin_x_; }
  /// \brief y of the lower-left corner [m].
  double originY() const { return origin_y_; }
  /// \brief Linear index of cell (ix, iy).
  std::size_t index(int ix, int iy) const { return static_cast<std::size_t>(iy) * cols_ + ix; }
  /// \brief Centre of cell (ix, iy) in the input frame [m].
  Eigen::Vector2d cellCentre(int ix, int iy) const {
    return {origin_x_ + (ix + 0.5) * resolution_, origin_y_ + (iy + 0.5) * resolution_};
  }
  /// \brief Cell holding (x, y) [m]; false if outside the grid.
  bool cellOf(double x, double y, int& ix, int& iy) const;

  /// \brief True if at least one point fell in cell i.
  bool observed(std::size_t i) const { return count_[i] > 0; }
  /// \brief Number of points in cell i.
  std::uint32_t count(std::size_t i) const { return count_[i]; }
  /// \brief Highest z in cell i [m]; NaN if unobserved.
  float maxHeight(std::size_t i) const { return max_[i]; }
  /// \brief Mean z in cell i [m]; NaN if unobserved.
  float meanHeight(std::size_t i) const { return mean_[i]; }
  /// \brief Lowest z in cell i [m]; NaN if unobserved.
  float minHeight(std::size_t i) const { return min_[i]; }
  /// \brief Height of cell i by statistic s [m]; NaN if unobserved.
  float height(std::size_t i, CellStatistic s) const { return heights(s)[i]; }
  /// \brief All heights by statistic s [m], row-major, NaN where unobserved.
  const std::vector<float>& heights(CellStatistic s) const {
    return s == CellStatistic::Max        ? max_
           : s == CellStatistic::Min      ? min_
           : s == CellStatistic::MidRange ? mid_
                                          : mean_;
  }
  /// \brief Per-cell point counts, row-major.
  const std::vector<std::uint32_t>& counts() const { return count_; }
  /// \brief Number of observed cells.
  std::size_t numObserved() const { return num_observed_; }
  /// \brief Observed mask, row-major (1 observed, 0 not).
  std::vector<std::uint8_t> observedMask() const;

  /// \brief For every point of the input cloud (cloud order): its cell index, or -1 if it was
  /// not used (non-finite, outside the extent, or not in the given indices).
  const std::vector<int>& pointCells() const { return point_cell_; }

 private:
  bool allocate(double min_x, double min_y, double max_x, double max_y);

  double resolution_ = 0.006;
  double origin_x_ = 0.0, origin_y_ = 0.0;
  double size_x_ = 0.0, size_y_ = 0.0;
  bool auto_extent_ = true;
  std::size_t max_cells_ = 4u << 20;
  int cols_ = 0, rows_ = 0;
  std::size_t num_observed_ = 0;
  std::vector<std::uint32_t> count_;
  std::vector<float> max_, mean_, min_, mid_;
  std::vector<int> point_cell_;
};

// Inline: compute() asks for every point, and an exported member of a shared library is not
// inlined into its own library's callers (it could be interposed).
inline bool Heightfield::cellOf(double x, double y, int& ix, int& iy) const {
  double fx = std::floor((x - origin_x_) / resolution_);
  double fy = std::floor((y - origin_y_) / resolution_);
  // Points exactly on the far border of a fitted extent belong to the last cell.
  if (fx == cols_ && auto_extent_) fx -= 1;
  if (fy == rows_ && auto_extent_) fy -= 1;
  // Compared as doubles before the cast: a point far outside a fixed extent (1e30 m) would
  // overflow int, which is undefined (UBSan, fuzz_bin). NaN fails every comparison.
  if (!(fx >= 0 && fy >= 0 && fx < cols_ && fy < rows_)) return false;
  ix = static_cast<int>(fx);
  iy = static_cast<int>(fy);
  return true;
}

}  // namespace pcl_terrain

#ifdef PCL_NO_PRECOMPILE
#include <pcl_terrain/stepfield/impl/heightfield.hpp>
#endif
