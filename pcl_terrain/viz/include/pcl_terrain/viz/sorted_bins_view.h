#pragma once
/// \file sorted_bins_view.h
/// \brief View 3: the bins sorted by magnitude (seed 001 Fig. 6, right column). Needs no display.
///
/// Bars of the largest counts in descending order (the first max_bars ranks), bars above
/// t_m * max highlighted, a dashed line at t_m * max and a vertical mark at rank t_n: the decision
/// tree's peakedness test holds when the highlighted bars end before the mark.

#include <pcl_terrain/hough/plane_hough_space.h>
#include <pcl_terrain/viz/canvas.h>
#include <pcl_terrain/viz/view_settings.h>

#include <cstdint>
#include <vector>

namespace pcl_terrain::viz {

/// \brief Where the bars go.
struct SortedBinsLayout {
  Rect plot;              ///< \brief bar area [px]; bars stand on plot.y1
  int bars = 0;           ///< \brief number of ranks drawn
  double max_hits = 0.0;  ///< \brief top of the value axis [count]
  /// \brief Pixel columns of the bar of rank r (0-based).
  Rect bar(int rank) const;
  /// \brief Row of a count on the value axis [px].
  int rowOf(double hits) const;
};

/// \brief Counts in descending order.
std::vector<std::uint32_t> sortedCounts(const PlaneHoughSpace& space);
/// \brief Layout for the options; max_bars caps the ranks shown (0: choose from t_n and the width).
SortedBinsLayout sortedBinsLayout(const PlaneHoughSpace& space, const ViewSettings& options,
                                  int max_bars = 0);
/// \brief Renders the view into memory.
Canvas renderSortedBins(const PlaneHoughSpace& space, const ViewSettings& options,
                        int max_bars = 0);

}  // namespace pcl_terrain::viz
