#pragma once
/// \file axis_ticks.h
/// \brief "Nice" tick values (1, 2, 5 x 10^k) for axes drawn on a Canvas.

#include <string>
#include <vector>

namespace pcl_terrain::viz {

/// \brief Tick values covering [lo, hi] with about target ticks, at multiples of 1, 2 or 5 x 10^k.
std::vector<double> niceTicks(double lo, double hi, int target = 6);
/// \brief Formats a tick value with just enough decimals for the tick step.
std::string formatTick(double value, double step);

}  // namespace pcl_terrain::viz
