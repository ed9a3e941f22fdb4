#include "pcl_terrain/ground/polar_zone_layout.h"

#include <algorithm>
#include <cmath>

namespace pcl_terrain {

namespace {
constexpr double kTwoPi = 6.283185307179586;
}

PolarZoneLayout::PolarZoneLayout(const GroundZoneSettings& settings) : settings_(settings) {
  settings_.validate();
  const GroundZoneSettings& s = settings_;
  // The ring lookup table's step: 5 cm, coarser only for very large ranges (survey clouds). Ring
  // edges are multiples of it, so the table is exact.
  const double step = std::max(0.05, s.max_range / 65536.0);
  inv_lut_step_ = static_cast<float>(1.0 / step);
  auto snap = [&](double r) { return std::round(r / step) * step; };
  edges_.push_back(snap(s.min_range));
  const double end = snap(s.max_range);
  while (edges_.back() < end - 1e-9) {
    const double r = edges_.back();
    const double width = std::max(s.cell_size, s.growth * r);
    double next = snap(r + width);
    if (next <= r) next = r + step;
    // A last sliver narrower than half a ring joins the ring before it.
    if (end - next < 0.5 * width) next = end;
    edges_.push_back(next);
  }
  for (int ring = 0; ring + 1 < static_cast<int>(edges_.size()); ++ring) {
    const double mid = 0.5 * (edges_[ring] + edges_[ring + 1]);
    const double arc = std::max(s.cell_size, s.growth * mid);
    const int n = static_cast<int>(std::lround(kTwoPi * mid / arc));
    sectors_.push_back(std::clamp(n, s.min_sectors, s.max_sectors));
    first_.push_back(static_cast<std::uint32_t>(ring_of_cell_.size()));
    ring_of_cell_.insert(ring_of_cell_.end(), static_cast<std::size_t>(sectors_.back()), ring);
  }
  for (std::uint32_t c = 0; c < ring_of_cell_.size(); ++c) {
    const int r = ring_of_cell_[c];
    const double mid = 0.5 * (edges_[r] + edges_[r + 1]), a = midAzimuth(c);
    centres_.emplace_back(mid * std::cos(a), mid * std::sin(a));
  }
  ring_lut_.resize(static_cast<std::size_t>(std::ceil(end / step)) + 1, numRings() - 1);
  int ring = 0;
  for (std::size_t k = 0; k < ring_lut_.size(); ++k) {
    const double r = (static_cast<double>(k) + 0.5) * step;
    while (ring + 1 < numRings() && r >= edges_[ring + 1]) ++ring;
    ring_lut_[k] = ring;
  }
}

std::uint32_t PolarZoneLayout::cellOf(float x, float y) const {
  return cellOfPolar(std::sqrt(x * x + y * y), fastAtan2(y, x));
}

std::uint32_t PolarZoneLayout::cell(int ring, int s) const {
  const int n = sectors_[ring];
  return first_[ring] + static_cast<std::uint32_t>(((s % n) + n) % n);
}

double PolarZoneLayout::midAzimuth(std::uint32_t c) const {
  const int ring = ring_of_cell_[c];
  return -M_PI + (sectorOf(c) + 0.5) * kTwoPi / sectors_[ring];
}

std::uint32_t PolarZoneLayout::innerNeighbour(std::uint32_t c) const {
  const int ring = ring_of_cell_[c];
  if (ring == 0) return kNoCell;
  const int n = sectors_[ring - 1];
  const double a = (midAzimuth(c) + M_PI) * n / kTwoPi;
  return cell(ring - 1, static_cast<int>(std::floor(a)));
}

std::uint32_t PolarZoneLayout::outerNeighbour(std::uint32_t c) const {
  const int ring = ring_of_cell_[c];
  if (ring + 1 >= numRings()) return kNoCell;
  const int n = sectors_[ring + 1];
  const double a = (midAzimuth(c) + M_PI) * n / kTwoPi;
  return cell(ring + 1, static_cast<int>(std::floor(a)));
}

void PolarZoneLayout::neighbours(std::uint32_t c, std::vector<std::uint32_t>& out) const {
  out.clear();
  const int ring = ring_of_cell_[c];
  const int s = sectorOf(c);
  const int n = sectors_[ring];
  if (n > 1) {
    out.push_back(cell(ring, s - 1));
    if (n > 2) out.push_back(cell(ring, s + 1));
  }
  // Cells of the adjacent rings whose azimuth span overlaps this one's.
  for (const int other : {ring - 1, ring + 1}) {
    if (other < 0 || other >= numRings()) continue;
    const int m = sectors_[other];
    const double lo = static_cast<double>(s) * m / n, hi = static_cast<double>(s + 1) * m / n;
    const int first = static_cast<int>(std::floor(lo + 1e-9));
    const int last = static_cast<int>(std::ceil(hi - 1e-9)) - 1;
    for (int k = first; k <= last; ++k) out.push_back(cell(other, k));
  }
}

}  // namespace pcl_terrain
