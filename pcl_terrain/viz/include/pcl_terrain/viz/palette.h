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
constexpr Rgb kBlockedPlane{220, 120,
                            20};   ///< \brief points on a winning plane that is not passable
constexpr Rgb kPass{20, 130, 40};  ///< \brief a test that holds
constexpr Rgb kFail{200, 30, 30};  ///< \brief a test that fails

constexpr Rgb kUnobserved{250, 190,
                          215};  ///< \brief heightfield cell with no point (pink: in no ramp)
constexpr Rgb kObserved{232, 232, 232};  ///< \brief backdrop of observed cells under the blocks
constexpr Rgb kPath{200, 30, 30};        ///< \brief the robot's path over a block map
constexpr Rgb kWinnerSlice{255, 140,
                           0};  ///< \brief frame of the accumulator slice holding the maximum
constexpr Rgb kWinnerCell{230, 30,
                          30};  ///< \brief frame of the accumulator entry holding the maximum

/// \brief Largest grey a non-peak bin can get, kept well below white so peaks stand out.
constexpr int kMaxGrey = 200;

/// \brief Grey for a non-peak bin: linear from black (0 hits) to kMaxGrey (t_m * max hits).
inline Rgb binGrey(double hits, double peak_level) {
  const double v = peak_level > 0 ? std::clamp(hits / peak_level, 0.0, 1.0) : 0.0;
  const auto g = static_cast<std::uint8_t>(std::lround(v * kMaxGrey));
  return {g, g, g};
}

/// \brief Height colour ramp (viridis-like: dark blue-violet low, yellow high) for t in [0, 1].
/// Perceptually ordered and never grey or pink, so unobserved cells and greys stay distinct.
inline Rgb heightRamp(double t) {
  static constexpr Rgb kStops[] = {
      {68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}};
  const double x = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0) * 4.0;
  const int i = std::min(3, static_cast<int>(x));
  const double f = x - i;
  const auto mix = [f](std::uint8_t a, std::uint8_t b) {
    return static_cast<std::uint8_t>(std::lround(a + f * (b - a)));
  };
  return {mix(kStops[i].r, kStops[i + 1].r), mix(kStops[i].g, kStops[i + 1].g),
          mix(kStops[i].b, kStops[i + 1].b)};
}

/// \brief Colour of height level i of n (ascending): the height ramp sampled evenly, so levels
/// read like the heightfield picture.
inline Rgb levelColour(int i, int n) {
  return heightRamp(n > 1 ? static_cast<double>(i) / (n - 1) : 0.5);
}

}  // namespace pcl_terrain::viz::palette
