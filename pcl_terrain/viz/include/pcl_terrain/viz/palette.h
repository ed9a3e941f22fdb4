#pragma once
/// \file palette.h
/// \brief The colours the views share, so that a legend means the same in every picture.

#include <pcl_terrain/viz/canvas.h>

#include <algorithm>
#include <cmath>

namespace pcl_terrain::viz::palette {

constexpr Rgb kBackground{255, 255, 255};  ///< \brief page
constexpr Rgb kInk{25, 25, 25};            ///< \brief text, axes, ticks
constexpr Rgb kFaint{150, 150, 150};       ///< \brief secondary ticks
constexpr Rgb kPeak{255, 255, 255};        ///< \brief a bin above t_m * max (seed 000 Fig. 9)
constexpr Rgb kFloorFrame{230, 30, 30};    ///< \brief frame of the floor bin
constexpr Rgb kMaxMarker{255, 140, 0};     ///< \brief arrows at bin_max, t_n mark
constexpr Rgb kThreshold{200, 0, 120};     ///< \brief the t_m * max line
constexpr Rgb kPlane{40, 170, 60};         ///< \brief points on the drivable plane
constexpr Rgb kBlockedPlane{220, 120, 20}; ///< \brief points on a winning plane that is not passable
constexpr Rgb kPass{20, 130, 40};          ///< \brief a test that holds
constexpr Rgb kFail{200, 30, 30};          ///< \brief a test that fails

/// \brief Largest grey a non-peak bin can get, kept well below white so peaks stand out.
constexpr int kMaxGrey = 200;

/// \brief Grey for a non-peak bin: linear from black (0 hits) to kMaxGrey (t_m * max hits).
inline Rgb binGrey(double hits, double peak_level) {
  const double v = peak_level > 0 ? std::clamp(hits / peak_level, 0.0, 1.0) : 0.0;
  const auto g = static_cast<std::uint8_t>(std::lround(v * kMaxGrey));
  return {g, g, g};
}

}  // namespace pcl_terrain::viz::palette
