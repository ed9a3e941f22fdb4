#pragma once
/// \file color_bar.h
/// \brief The vertical colour legend the 2-D views share: a value ramp with nice ticks and a unit.

#include <pcl_terrain/viz/canvas.h>

#include <functional>
#include <string>

namespace pcl_terrain::viz {

/// \brief Fills bar with colour(v) for v from lo (bottom row) to hi (top row), frames it, ticks it
/// at niceTicks(lo, max(hi, lo + 1)) inside [lo, hi] on the right, and writes label under it.
/// Values are in the caller's unit (hits, mm, ...); the label should name that unit.
void drawColorBar(Canvas& canvas, const Rect& bar, double lo, double hi,
                  const std::function<Rgb(double)>& colour, const std::string& label);

/// \brief A small framed swatch of colour c at (x, y) [px, top-left] with text to its right;
/// returns the row [px] below it for the next swatch.
int drawSwatch(Canvas& canvas, int x, int y, Rgb c, const std::string& text);

}  // namespace pcl_terrain::viz
