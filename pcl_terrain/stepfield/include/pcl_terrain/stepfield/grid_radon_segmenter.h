#pragma once
/// \file grid_radon_segmenter.h
/// \brief Find the stepfield grids in a levelled cloud and segment the cloud by grid (seed 003, III
/// B).

#include <pcl_terrain/stepfield/grid_pose.h>
#include <pcl_terrain/stepfield/grid_radon_transform.h>
#include <pcl_terrain/stepfield/heightfield.h>
#include <pcl_terrain/stepfield/masked_sobel.h>

#include <pcl/PointIndices.h>
#include <pcl/pcl_base.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace pcl_terrain {

/// \brief One grid found by the segmenter.
struct GridHypothesis {
  GridPose pose;  ///< \brief grid in the input (robot) frame [rad, m]
  GridPose
      heightfield_pose;     ///< \brief same grid with the heightfield's lower-left corner as origin
  GridRadonPeak peak;       ///< \brief accumulator entry it came from (in its own pass)
  std::size_t support = 0;  ///< \brief edge cells lying on its lines
  std::size_t region_cells = 0;  ///< \brief heightfield cells assigned to it
};

/// \brief Heightfield -> masked Sobel -> grid Radon transform -> grids and their regions.
///
/// Input frame: levelled robot frame (x forward, y left, z up) [m], ground at z = 0 is not
/// required (only height differences matter here). Output: one pcl::PointIndices per grid
/// found, in the order found (strongest first), holding the input points of its region.
/// Further grids are searched after removing the edges explained by the earlier ones, so a
/// second patch whose grid is not a whole number of cells from the first is found too.
template <typename PointT>
class GridRadonSegmenter : public pcl::PCLBase<PointT> {
 public:
  using Ptr = std::shared_ptr<GridRadonSegmenter<PointT>>;
  using ConstPtr = std::shared_ptr<const GridRadonSegmenter<PointT>>;
  using PointCloud = pcl::PointCloud<PointT>;

  GridRadonSegmenter() = default;

  /// \brief Heightfield cell [m] (default 0.006); throws std::invalid_argument unless > 0.
  void setHeightfieldResolution(double r) { heightfield_.setResolution(r); }
  /// \brief Heightfield cell [m].
  double getHeightfieldResolution() const { return heightfield_.getResolution(); }
  /// \brief Fixed heightfield rectangle (lower-left corner, size) [m]; see Heightfield::setExtent.
  void setHeightfieldExtent(double x0, double y0, double sx, double sy) {
    heightfield_.setExtent(x0, y0, sx, sy);
  }
  /// \brief Grid cell side [m] (default 0.09, the seed's block); checked against the
  /// heightfield cell when segment() runs (must be a whole multiple). Throws unless > 0.
  void setGridCellSize(double cell);
  /// \brief Grid cell side [m].
  double getGridCellSize() const { return cell_; }
  /// \brief Theta step [rad] (default 1 deg); throws unless in (0, pi/2].
  void setThetaStep(double step);
  /// \brief Theta step [rad].
  double getThetaStep() const { return theta_step_; }
  /// \brief Minimum Sobel strength of an edge cell [m] (default 0.025).
  void setEdgeThreshold(double t) { sobel_.setThreshold(t); }
  /// \brief Minimum Sobel strength of an edge cell [m].
  double getEdgeThreshold() const { return sobel_.getThreshold(); }
  /// \brief Heightfield statistic the edges are found on (default Max, see MaskedSobel).
  void setEdgeStatistic(CellStatistic s) { sobel_.setStatistic(s); }
  /// \brief Heightfield statistic the edges are found on.
  CellStatistic getEdgeStatistic() const { return sobel_.getStatistic(); }
  /// \brief Most grids to look for (default 3); throws unless >= 1.
  void setMaxGrids(int n);
  /// \brief Most grids to look for.
  int getMaxGrids() const { return max_grids_; }
  /// \brief Fewest edge cells on a grid's lines for it to count as found (default 60).
  void setMinGridSupport(std::size_t n) { min_support_ = n; }
  /// \brief Fewest edge cells on a grid's lines for it to count as found.
  std::size_t getMinGridSupport() const { return min_support_; }
  /// \brief Distance from a grid line within which an edge cell supports it [m] (default 0.009,
  /// 1.5 heightfield cells: a step's edge is two cells wide). Throws unless >= 0.
  void setLineTolerance(double t);
  /// \brief Distance from a grid line within which an edge cell supports it [m].
  double getLineTolerance() const { return line_tolerance_; }
  /// \brief Largest angle between an edge cell's gradient and a line's normal for it to support
  /// that line [rad] (default 20 deg); throws unless in [0, pi/2].
  void setDirectionTolerance(double a);
  /// \brief Largest angle between an edge cell's gradient and a line's normal [rad].
  double getDirectionTolerance() const { return direction_tolerance_; }
  /// \brief Fewest supporting edge cells on a grid cell's border for it to join the region (default
  /// 10).
  void setMinCellBorderSupport(int n) { min_cell_border_ = n; }
  /// \brief Fewest supporting edge cells on a grid cell's border for it to join the region.
  int getMinCellBorderSupport() const { return min_cell_border_; }

  /// \brief Run the pipeline on the input cloud (and indices). Returns false with PCL_ERROR and
  /// empty, well-formed outputs on an empty cloud, an empty heightfield, no edges, a cell that
  /// is not a whole multiple of the heightfield cell, or no grid found.
  bool segment(std::vector<pcl::PointIndices>& regions);

  /// \brief Grids of the last segment(), strongest first.
  const std::vector<GridHypothesis>& getGrids() const { return grids_; }
  /// \brief Heightfield of the last segment().
  const Heightfield& getHeightfield() const { return heightfield_; }
  /// \brief Edge image of the last segment().
  const EdgeImage& getEdges() const { return edges_; }
  /// \brief Accumulator of the first pass (all edges) of the last segment(), for viewing (Fig. 5);
  /// null before.
  typename GridRadonTransform::ConstPtr getTransform() const { return first_transform_; }
  /// \brief Per heightfield cell: index of the grid whose region holds it, or -1.
  const std::vector<int>& getCellLabels() const { return cell_labels_; }

 protected:
  using pcl::PCLBase<PointT>::input_;
  using pcl::PCLBase<PointT>::indices_;
  using pcl::PCLBase<PointT>::initCompute;
  using pcl::PCLBase<PointT>::deinitCompute;

  /// \brief Name used in messages.
  std::string getClassName() const { return "GridRadonSegmenter"; }

 private:
  void clearResults();

  Heightfield heightfield_;
  MaskedSobel sobel_;
  double cell_ = 0.09;
  double theta_step_ = M_PI / 180.0;
  int max_grids_ = 3;
  std::size_t min_support_ = 60;
  double line_tolerance_ = 0.009;
  int min_cell_border_ = 10;
  double direction_tolerance_ = 20.0 * M_PI / 180.0;

  std::vector<GridHypothesis> grids_;
  EdgeImage edges_;
  typename GridRadonTransform::Ptr first_transform_;
  std::vector<int> cell_labels_;
};

}  // namespace pcl_terrain

#ifdef PCL_NO_PRECOMPILE
#include <pcl_terrain/stepfield/impl/grid_radon_segmenter.hpp>
#endif
