#pragma once
/// \file table1_report.h
/// \brief The Markdown rows of seed 003's Table I that both stepfield evaluations print (the
/// hand-built scenes of eval_stepfield and the simulator's of eval_sim_stepfield), so that their
/// tables read the same.

#include <pcl_terrain/stepfield/height_levels.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace pcl_terrain::table1 {

/// \brief a / b in percent, 0 when b is 0.
inline double percent(std::size_t a, std::size_t b) {
  return b ? 100.0 * static_cast<double>(a) / static_cast<double>(b) : 0.0;
}

/// \brief Where the grid error is measured: the centroid (x, y) of the cloud's finite points [m].
template <typename Cloud>
Eigen::Vector2d dataCentroid(const Cloud& cloud) {
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  int n = 0;
  for (const auto& p : cloud)
    if (std::isfinite(p.x)) {
      c += Eigen::Vector2d(p.x, p.y);
      ++n;
    }
  return c / std::max(n, 1);
}

/// \brief The table's heading and rule.
inline void printHeader() {
  std::printf(
      "| set | blocks | correct | 50 as 100 | other | theta err [deg] | offset err [mm] |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
}

/// \brief One frame's row: its 1-based number, block levels, grid angle error [deg] and offset
/// error [mm].
inline void printRow(int frame, const LevelScore& s, double theta_err_deg, double offset_err_mm) {
  std::printf("| %d | %zu | %.1f%% | %.1f%% | %.1f%% | %.2f | %.1f |\n", frame, s.blocks,
              percent(s.correct, s.blocks), percent(s.lowest_as_next, s.blocks),
              percent(s.other, s.blocks), theta_err_deg, offset_err_mm);
}

/// \brief The sum row and the grid-recovery line (theta <= 1 deg, offsets <= 6 mm).
inline void printSummary(const LevelScore& total, int found, int recovered, int frames) {
  std::printf("| sum | %zu | %.1f%% | %.1f%% | %.1f%% | | |\n", total.blocks,
              percent(total.correct, total.blocks), percent(total.lowest_as_next, total.blocks),
              percent(total.other, total.blocks));
  std::printf(
      "grid found in %d / %d frames; recovered (theta <= 1 deg, offsets <= 6 mm at the data "
      "centroid) in %d / %d = %.1f%%\n",
      found, frames, recovered, frames, frames ? 100.0 * recovered / frames : 0.0);
}

}  // namespace pcl_terrain::table1
