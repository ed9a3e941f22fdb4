#pragma once
/// \file polar_zone_layout.h
/// \brief The polar cells of HoughGroundSegmentation: rings around the sensor cut into sectors.

#include <pcl_terrain/ground/ground_segmentation_settings.h>

#include <Eigen/Core>

#include <algorithm>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace pcl_terrain {

/// \brief atan2(y, x) within 2e-4 rad, branch-free so that the binning loop vectorises [rad].
inline float fastAtan2(float y, float x) {
  const float ax = std::fabs(x), ay = std::fabs(y);
  const float hi = std::max(ax, ay), lo = std::min(ax, ay);
  const float t = lo / std::max(hi, 1e-30f);
  const float t2 = t * t;
  // Minimax polynomial for atan on [0, 1].
  float a = ((-0.0464964749f * t2 + 0.15931422f) * t2 - 0.327622764f) * t2 * t + t;
  a = ay > ax ? 1.57079637f - a : a;
  a = x < 0.f ? 3.14159274f - a : a;
  return y < 0.f ? -a : a;
}

/// \brief Rings of growing width from min_range to max_range, each ring cut into sectors about as
/// long as the ring is wide. Cells are numbered ring by ring from the sensor outward, sectors
/// counter- clockwise from azimuth -pi. Coordinates are horizontal, in the levelled frame centred
/// on the sensor [m].
class PolarZoneLayout {
 public:
  /// \brief Number meaning "no cell" (outside the rings).
  static constexpr std::uint32_t kNoCell = 0xFFFFFFFFu;

  /// \brief Builds the rings; throws std::invalid_argument if the settings are impossible.
  explicit PolarZoneLayout(const GroundZoneSettings& settings = GroundZoneSettings());

  /// \brief The settings it was built from.
  const GroundZoneSettings& settings() const { return settings_; }
  /// \brief Number of rings.
  int numRings() const { return static_cast<int>(sectors_.size()); }
  /// \brief Number of cells of all rings.
  std::size_t numCells() const { return ring_of_cell_.size(); }
  /// \brief Inner radius of ring [m].
  double ringInner(int ring) const { return edges_[ring]; }
  /// \brief Outer radius of ring [m].
  double ringOuter(int ring) const { return edges_[ring + 1]; }
  /// \brief Number of sectors of ring.
  int sectors(int ring) const { return sectors_[ring]; }
  /// \brief Index of the first cell of ring.
  std::uint32_t firstCell(int ring) const { return first_[ring]; }
  /// \brief Ring of a cell.
  int ringOf(std::uint32_t cell) const { return ring_of_cell_[cell]; }
  /// \brief Sector of a cell within its ring.
  int sectorOf(std::uint32_t cell) const {
    return static_cast<int>(cell - first_[ring_of_cell_[cell]]);
  }
  /// \brief Ring of a horizontal range r [m]; -1 outside [min_range, max_range].
  int ringOfRange(float r) const {
    if (!(r >= static_cast<float>(edges_.front()) && r <= static_cast<float>(edges_.back())))
      return -1;
    const auto k = static_cast<std::size_t>(r * inv_lut_step_);
    return k < ring_lut_.size() ? ring_lut_[k] : ring_lut_.back();
  }
  /// \brief Cell of a horizontal position (x, y) [m], kNoCell outside the rings.
  std::uint32_t cellOf(float x, float y) const;
  /// \brief Cell of horizontal range r [m] (within [min_range, max_range]) and azimuth a [rad] in
  /// [-pi, pi].
  std::uint32_t cellOfPolar(float r, float a) const {
    const int ring = ringOfRange(r);
    if (ring < 0) return kNoCell;
    const int n = sectors_[ring];
    const int s = static_cast<int>((a + 3.14159265f) * (static_cast<float>(n) * 0.159154943f));
    return first_[ring] + static_cast<std::uint32_t>(s < 0 ? 0 : (s >= n ? n - 1 : s));
  }
  /// \brief The cell of sector s (taken modulo the sector count) of ring.
  std::uint32_t cell(int ring, int s) const;
  /// \brief Centre of a cell: mid radius, mid azimuth [m].
  const Eigen::Vector2d& centre(std::uint32_t cell) const { return centres_[cell]; }
  /// \brief Azimuth of the middle of a cell [rad].
  double midAzimuth(std::uint32_t cell) const;
  /// \brief The cell of ring - 1 under the cell's mid azimuth (kNoCell in the first ring).
  std::uint32_t innerNeighbour(std::uint32_t cell) const;
  /// \brief The cell of ring + 1 under the cell's mid azimuth (kNoCell in the last ring).
  std::uint32_t outerNeighbour(std::uint32_t cell) const;
  /// \brief The cells sharing an edge with cell: both lateral ones, the inner and outer ones its
  /// azimuth span overlaps.
  void neighbours(std::uint32_t cell, std::vector<std::uint32_t>& out) const;
  /// \brief Radial width of a cell's ring [m].
  double ringWidth(int ring) const { return edges_[ring + 1] - edges_[ring]; }

 private:
  GroundZoneSettings settings_;
  std::vector<double> edges_;             // ring radii, numRings() + 1
  std::vector<int> sectors_;              // per ring
  std::vector<std::uint32_t> first_;      // first cell per ring
  std::vector<int> ring_of_cell_;         // per cell
  std::vector<Eigen::Vector2d> centres_;  // per cell
  std::vector<int> ring_lut_;             // ring per range step
  float inv_lut_step_ = 20.f;             // 1 / range step of ring_lut_ [1/m]
};

}  // namespace pcl_terrain
