#pragma once
/// \file decision_overlay.h
/// \brief The header band of every 2-D view: title, subtitle and, with --classify, the decision.

#include <pcl_terrain/viz/canvas.h>
#include <pcl_terrain/viz/view_settings.h>

#include <string>
#include <vector>

namespace pcl_terrain::viz {

/// \brief One overlay line and whether its test holds (decides its colour).
struct OverlayLine {
  std::string text;
  bool holds = true;
};

/// \brief The overlay text: class and passability, then the three tests of Algorithm 3.
std::vector<OverlayLine> overlayLines(const DecisionSummary& decision);
/// \brief Height [px] of the header band for these options (the overlay makes it taller).
int headerHeight(const ViewSettings& options);
/// \brief Draws title and subtitle top-left and the overlay (if any) top-right; returns the band.
Rect drawHeader(Canvas& canvas, const ViewSettings& options, const std::string& view_name,
                const std::string& subtitle);

}  // namespace pcl_terrain::viz
