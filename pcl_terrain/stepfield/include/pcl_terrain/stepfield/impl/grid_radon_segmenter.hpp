#pragma once
/// \file grid_radon_segmenter.hpp
/// \brief Template body of GridRadonSegmenter.

#include <pcl_terrain/stepfield/grid_frame.h>
#include <pcl_terrain/stepfield/grid_radon_segmenter.h>
#include <pcl_terrain/stepfield/grid_regions.h>

#include <pcl/console/print.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <unordered_set>

namespace pcl_terrain {

template <typename PointT>
void GridRadonSegmenter<PointT>::setGridCellSize(double cell) {
  if (!std::isfinite(cell) || cell <= 0.0)
    throw std::invalid_argument("GridRadonSegmenter: grid cell must be finite and > 0 [m]");
  cell_ = cell;
}

template <typename PointT>
void GridRadonSegmenter<PointT>::setThetaStep(double step) {
  if (!std::isfinite(step) || step <= 0.0 || step > 0.5 * M_PI)
    throw std::invalid_argument("GridRadonSegmenter: theta step must be in (0, pi/2] [rad]");
  theta_step_ = step;
}

template <typename PointT>
void GridRadonSegmenter<PointT>::setMaxGrids(int n) {
  if (n < 1) throw std::invalid_argument("GridRadonSegmenter: max grids must be >= 1");
  max_grids_ = n;
}

template <typename PointT>
void GridRadonSegmenter<PointT>::setLineTolerance(double t) {
  if (!std::isfinite(t) || t < 0.0)
    throw std::invalid_argument("GridRadonSegmenter: line tolerance must be finite and >= 0 [m]");
  line_tolerance_ = t;
}

template <typename PointT>
void GridRadonSegmenter<PointT>::setDirectionTolerance(double a) {
  if (!(a >= 0.0 && a <= 0.5 * M_PI))
    throw std::invalid_argument(
        "GridRadonSegmenter: direction tolerance must be in [0, pi/2] [rad]");
  direction_tolerance_ = a;
}

template <typename PointT>
void GridRadonSegmenter<PointT>::clearResults() {
  grids_.clear();
  edges_ = EdgeImage();
  first_transform_.reset();
  cell_labels_.clear();
}

template <typename PointT>
bool GridRadonSegmenter<PointT>::segment(std::vector<pcl::PointIndices>& regions) {
  regions.clear();
  clearResults();
  heightfield_.clear();
  if (!initCompute()) {
    PCL_ERROR("[pcl_terrain::%s::segment] no input cloud\n", getClassName().c_str());
    return false;
  }
  struct Deinit {
    GridRadonSegmenter* self;
    ~Deinit() { self->deinitCompute(); }
  } deinit{this};
  if (input_->empty() || indices_->empty()) {
    PCL_ERROR("[pcl_terrain::%s::segment] empty input cloud\n", getClassName().c_str());
    return false;
  }
  GridRadonTransform::Ptr transform;
  try {
    transform =
        std::make_shared<GridRadonTransform>(cell_, heightfield_.getResolution(), theta_step_);
  } catch (const std::invalid_argument& e) {
    PCL_ERROR("[pcl_terrain::%s::segment] %s (cell %.4f m, heightfield cell %.4f m)\n",
              getClassName().c_str(), e.what(), cell_, heightfield_.getResolution());
    return false;
  }
  if (!heightfield_.compute(*input_, indices_.get())) {
    PCL_ERROR("[pcl_terrain::%s::segment] empty heightfield\n", getClassName().c_str());
    return false;
  }
  sobel_.compute(heightfield_, edges_);
  cell_labels_.assign(heightfield_.size(), -1);
  if (edges_.edge_cells.empty()) {
    PCL_ERROR("[pcl_terrain::%s::segment] no edges in the heightfield\n", getClassName().c_str());
    return false;
  }

  // Edge cell centres relative to the heightfield's lower-left corner (the seed's origin).
  const double res = heightfield_.getResolution();
  std::vector<Eigen::Vector2f> active;
  std::vector<int> active_cell;
  std::vector<float> active_dir;
  for (int c : edges_.edge_cells) {
    active_dir.push_back(edges_.direction[c]);
    const int ix = c % heightfield_.cols(), iy = c / heightfield_.cols();
    active.emplace_back(static_cast<float>((ix + 0.5) * res), static_cast<float>((iy + 0.5) * res));
    active_cell.push_back(c);
  }
  const Eigen::Vector2d origin(heightfield_.originX(), heightfield_.originY());
  const std::vector<Eigen::Vector2f> all_points = active;
  const std::vector<float> all_dir = active_dir;

  for (int g = 0; g < max_grids_ && active.size() >= min_support_; ++g) {
    transform->compute(active);
    if (g == 0) first_transform_ = std::make_shared<GridRadonTransform>(*transform);
    const GridRadonPeak peak = transform->peak();
    if (!peak.valid()) break;
    GridHypothesis hyp;
    hyp.peak = peak;
    const double theta = refineTheta(*transform, peak);
    const Eigen::Vector2d off = refineOffsets(*transform, peak, theta);
    hyp.heightfield_pose = GridPose{theta, off.x(), off.y(), cell_}.normalised();
    // Back to the input frame: the heightfield origin sits at `origin` of the input frame.
    hyp.pose = hyp.heightfield_pose.shiftedOrigin(-origin).normalised();
    const std::vector<int> support = supportingPoints(active, hyp.heightfield_pose, line_tolerance_,
                                                      &active_dir, direction_tolerance_);
    hyp.support = support.size();
    if (hyp.support < min_support_) break;
    bool duplicate = false;
    for (const GridHypothesis& other : grids_) {
      const GridPoseError e = compareGrids(hyp.pose, other.pose);
      duplicate |= e.theta < 1.5 * theta_step_ && e.offset < 1.5 * res;
    }
    if (duplicate) break;

    // Provisional region (grid cells outlined by enough supporting edges, first claim wins),
    // only to take the edges it explains out of the search for the next grid.
    GridCellCounts border = borderSupport(active, support, hyp.heightfield_pose, line_tolerance_);
    GridCellCounts core;
    for (const auto& kv : border)
      if (kv.second >= min_cell_border_) core.insert(kv);
    if (core.empty()) break;
    const GridFrame frame(hyp.heightfield_pose);
    LastCellMemo<bool> in_core;
    for (int iy = 0; iy < heightfield_.rows(); ++iy) {
      for (int ix = 0; ix < heightfield_.cols(); ++ix) {
        const std::size_t c = heightfield_.index(ix, iy);
        if (!heightfield_.observed(c) || cell_labels_[c] >= 0) continue;
        const Eigen::Vector2i ab = frame.cellOf({(ix + 0.5) * res, (iy + 0.5) * res});
        const std::int64_t key = packCell(ab.x(), ab.y());
        if (in_core.get(key, [&] { return core.count(key) > 0; })) {
          cell_labels_[c] = g;
          ++hyp.region_cells;
        }
      }
    }
    // Remove the edges this grid explains: its supporting edges and every edge inside its region.
    std::unordered_set<int> used(support.begin(), support.end());
    std::vector<Eigen::Vector2f> rest;
    std::vector<int> rest_cell;
    std::vector<float> rest_dir;
    for (std::size_t k = 0; k < active.size(); ++k) {
      if (used.count(static_cast<int>(k)) || cell_labels_[active_cell[k]] >= 0) continue;
      rest.push_back(active[k]);
      rest_cell.push_back(active_cell[k]);
      rest_dir.push_back(active_dir[k]);
    }
    active.swap(rest);
    active_cell.swap(rest_cell);
    active_dir.swap(rest_dir);
    grids_.push_back(hyp);
  }

  if (grids_.empty()) {
    PCL_ERROR("[pcl_terrain::%s::segment] no grid found (%zu edge cells)\n", getClassName().c_str(),
              edges_.edge_cells.size());
    return false;
  }
  // Final regions, fair to every grid: each edge supports only the grid whose line it lies
  // nearest to, each grid's core is the grid cells its own edges outline, and a heightfield
  // cell in several cores goes to the grid with the most edges around that cell.
  std::vector<GridFrame> frames;
  for (const GridHypothesis& g : grids_) frames.emplace_back(g.heightfield_pose);
  std::vector<std::vector<int>> own(grids_.size());
  for (std::size_t k = 0; k < all_points.size(); ++k) {
    int best = -1;
    double best_d = std::numeric_limits<double>::infinity();
    for (std::size_t g = 0; g < grids_.size(); ++g) {
      const double d = supportDistance(all_points[k], all_dir[k], frames[g], line_tolerance_,
                                       direction_tolerance_);
      if (d < best_d) {
        best_d = d;
        best = static_cast<int>(g);
      }
    }
    if (best >= 0) own[best].push_back(static_cast<int>(k));
  }
  std::vector<GridCellCounts> cores(grids_.size());
  for (std::size_t g = 0; g < grids_.size(); ++g) {
    for (const auto& kv :
         borderSupport(all_points, own[g], grids_[g].heightfield_pose, line_tolerance_))
      if (kv.second >= min_cell_border_) cores[g].insert(kv);
    grids_[g].support = own[g].size();
    grids_[g].region_cells = 0;
  }
  std::fill(cell_labels_.begin(), cell_labels_.end(), -1);
  // Per grid: the core count of the last grid cell, -1 outside the core (never the best).
  std::vector<LastCellMemo<int>> core_count(grids_.size());
  for (int iy = 0; iy < heightfield_.rows(); ++iy) {
    for (int ix = 0; ix < heightfield_.cols(); ++ix) {
      const std::size_t c = heightfield_.index(ix, iy);
      if (!heightfield_.observed(c)) continue;
      int best = -1, best_n = 0;
      for (std::size_t g = 0; g < grids_.size(); ++g) {
        const Eigen::Vector2i ab = frames[g].cellOf({(ix + 0.5) * res, (iy + 0.5) * res});
        const std::int64_t key = packCell(ab.x(), ab.y());
        const int n = core_count[g].get(key, [&] {
          const auto it = cores[g].find(key);
          return it != cores[g].end() ? it->second : -1;
        });
        if (n > best_n) {
          best = static_cast<int>(g);
          best_n = n;
        }
      }
      if (best >= 0) {
        cell_labels_[c] = best;
        ++grids_[best].region_cells;
      }
    }
  }

  // Grow each region by one grid cell into unclaimed cells: flat runs of equal posts have no
  // edges between them, yet belong to the grid around them. Where two regions could grow into
  // the same cell, the one with more core cells around it takes it.
  std::vector<LastCellMemo<int>> cores_around(grids_.size());
  for (int iy = 0; iy < heightfield_.rows(); ++iy) {
    for (int ix = 0; ix < heightfield_.cols(); ++ix) {
      const std::size_t c = heightfield_.index(ix, iy);
      if (!heightfield_.observed(c) || cell_labels_[c] >= 0) continue;
      int best = -1, best_count = 0;
      for (std::size_t g = 0; g < grids_.size(); ++g) {
        const Eigen::Vector2i ab = frames[g].cellOf({(ix + 0.5) * res, (iy + 0.5) * res});
        const int n = cores_around[g].get(packCell(ab.x(), ab.y()), [&] {
          int around = 0;
          for (int da = -1; da <= 1; ++da)
            for (int db = -1; db <= 1; ++db)
              around += cores[g].count(packCell(ab.x() + da, ab.y() + db)) > 0;
          return around;
        });
        if (n > best_count) {
          best = static_cast<int>(g);
          best_count = n;
        }
      }
      if (best >= 0) {
        cell_labels_[c] = best;
        ++grids_[best].region_cells;
      }
    }
  }

  regions.resize(grids_.size());
  const std::vector<int>& point_cells = heightfield_.pointCells();
  for (std::size_t i = 0; i < point_cells.size(); ++i) {
    if (point_cells[i] < 0) continue;
    const int label = cell_labels_[point_cells[i]];
    if (label >= 0) regions[label].indices.push_back(static_cast<int>(i));
  }
  for (pcl::PointIndices& r : regions) r.header = input_->header;
  return true;
}

}  // namespace pcl_terrain
