#pragma once
/// \file histogram_view.h
/// \brief View 1: the flattened Hough histogram of seed 000 Fig. 9. Needs no display.
///
/// Origin top-left; distance bins run downward (d_min at the top); the horizontal axis holds every
/// (rho_x, rho_y) pair with rho_x iterating fastest inside each rho_y block, the counts() order.
/// Bins with more than t_m * hits(bin_max) are white; all others share one linear grey scale from
/// black (0 hits) to light grey (t_m * max), so pictures of different clouds compare. The floor
/// bin is framed in red; arrows on the top and right edges point at bin_max.

#include <pcl_terrain/hough/plane_hough_space.h>
#include <pcl_terrain/viz/canvas.h>
#include <pcl_terrain/viz/view_settings.h>

namespace pcl_terrain::viz {

/// \brief Where the histogram's cells and legend go for a space and options.
struct HistogramLayout {
  Rect plot;        ///< \brief the cell area [px]
  int columns = 0;  ///< \brief angle pairs (rho_x fastest)
  int rows = 0;     ///< \brief distance bins, d_min at the top
  Rect color_bar;   ///< \brief the grey-scale legend [px]
  /// \brief Pixels of a bin's cell; empty if the image is too small to give it a pixel.
  Rect cell(const PlaneHoughSpace& space, const HoughBin& bin) const;
};

/// \brief Computes the layout (deterministic, so tests can find pixels); throws
/// std::invalid_argument if the image is too small to hold the axes.
HistogramLayout histogramLayout(const PlaneHoughSpace& space, const ViewSettings& options);
/// \brief Renders the view into memory.
Canvas renderHistogram(const PlaneHoughSpace& space, const ViewSettings& options);

}  // namespace pcl_terrain::viz
