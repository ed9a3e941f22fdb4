// Ring by ring outward: each cell's ground predicted from its inner neighbours, voted for in the
// shared cell space relative to that prediction, the lowest supported surface refined and tested.
#include "pcl_terrain/ground/ground_segmenter.h"

#include "ground_internal.h"

#include <algorithm>
#include <cmath>

namespace pcl_terrain {

namespace detail {

HoughSpaceSettings symmetricSpaceParameters(double angle_range, double angle_step, double d_min,
                                            double d_max, double d_resolution) {
  HoughSpaceSettings p;
  p.rho_x_min = p.rho_y_min = -angle_range;
  p.rho_x_max = p.rho_y_max = angle_range;
  p.angular_resolution = angle_step;
  p.d_min = d_min;
  p.d_max = d_max;
  p.d_resolution = d_resolution;
  return p;
}

HoughSpaceSettings cellSpaceParameters(const GroundCellVoteSettings& vote) {
  return symmetricSpaceParameters(vote.angle_range, vote.angle_step, -vote.below,
                                  -vote.below + kCellBins * vote.bin_size, vote.bin_size);
}

}  // namespace detail

void GroundSegmenter::fitCells() {
  for (int ring = 0; ring < layout_.numRings(); ++ring) {
    const std::uint32_t first = layout_.firstCell(ring);
    const std::uint32_t end = first + static_cast<std::uint32_t>(layout_.sectors(ring));
    // Within a ring every cell depends only on the ring inside it: the order does not matter.
    for (std::uint32_t c = first; c < end; ++c) predictCell(c);
    for (std::uint32_t c = first; c < end; ++c) fitCell(c);
  }
}

void GroundSegmenter::predictCell(std::uint32_t c) {
  CellState& s = state_[c];
  s.source = PolarZoneLayout::kNoCell;
  const std::uint32_t inner = layout_.innerNeighbour(c);
  if (inner == PolarZoneLayout::kNoCell) {
    // The first ring: the seed, the ground around the sensor.
    s.prediction = seed_plane_;
    s.age = has_seed_plane_ ? 0 : 1;
  } else {
    // The inner neighbour under the mid azimuth, or the one beside it with the best-supported
    // ground.
    const int ring = layout_.ringOf(inner);
    const int sector = layout_.sectorOf(inner);
    std::uint32_t best = PolarZoneLayout::kNoCell;
    std::uint32_t best_support = 0;
    for (const int offset : {0, -1, 1}) {
      const std::uint32_t k = layout_.cell(ring, sector + offset);
      const GroundCell& g = grid_.cells[k];
      // The cell under the azimuth counts double: it is the nearer one.
      const std::uint32_t support = g.observed ? g.ground_points * (offset == 0 ? 2u : 1u) : 0u;
      if (support > best_support) {
        best = k;
        best_support = support;
      }
    }
    s.source = best;
    if (best != PolarZoneLayout::kNoCell) {
      s.prediction = grid_.cells[best].plane;
      s.age = 0;
    } else {
      s.prediction = state_[inner].prediction;
      s.age = state_[inner].age + 1;
    }
  }
  // A sequence: where nothing nearer saw the ground, last scan's plane of this cell is the best
  // guess.
  if (settings_.use_priors && s.age > 0 && prior_valid_[c]) {
    s.prediction = prior_planes_[c];
    s.age = 1;
  }
}

float GroundSegmenter::lowerSurface(std::size_t n) {
  const GroundDecisionSettings& dec = settings_.decision;
  if (dec.reanchor_share <= 0.0) return 0.f;
  const float bottom = static_cast<float>(-settings_.vote.below);
  below_.clear();
  for (std::size_t i = 0; i < n; ++i)
    if (uz_[i] < bottom) below_.push_back(uz_[i]);
  const std::size_t m = std::max<std::size_t>(dec.min_support, 1);
  if (below_.size() < m ||
      static_cast<double>(below_.size()) < dec.reanchor_share * static_cast<double>(n))
    return 0.f;
  // The lowest m points within one slab (two bins) of each other: a surface, not a stray return.
  std::sort(below_.begin(), below_.end());
  const float slab = static_cast<float>(2.0 * settings_.vote.bin_size);
  for (std::size_t i = 0; i + m <= below_.size(); ++i)
    if (below_[i + m - 1] - below_[i] <= slab) return below_[i];
  return 0.f;
}

void GroundSegmenter::fitCell(std::uint32_t c) {
  const GroundDecisionSettings& dec = settings_.decision;
  const CellState& s = state_[c];
  GroundCell& g = grid_.cells[c];
  const std::uint32_t begin = cell_begin_[c];
  const std::size_t n = cell_begin_[c + 1] - begin;
  g.points = static_cast<std::uint32_t>(n);
  g.plane = s.prediction;
  g.has_plane = false;
  g.observed = false;
  if (n < dec.min_points) {
    // Too few points to fit: the few there are still get the prediction, if it is recent.
    g.has_plane = n > 0 && s.age <= 1;
    return;
  }
  // Local coordinates: horizontal from the cell centre, vertical from the predicted ground.
  const Eigen::Vector2d centre = layout_.centre(c);
  const float cx = static_cast<float>(centre.x()), cy = static_cast<float>(centre.y());
  HeightPlane p = s.prediction;
  const float pa = static_cast<float>(p.a), pb = static_cast<float>(p.b);
  const float pc = static_cast<float>(p.a * centre.x() + p.b * centre.y() + p.c);
  ux_.resize(n);
  uy_.resize(n);
  uz_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const float u = sx_[begin + i] - cx, v = sy_[begin + i] - cy;
    ux_[i] = u;
    uy_[i] = v;
    uz_[i] = sz_[begin + i] - (pa * u + pb * v + pc);
  }
  // The ground is never above a well-supported surface below it: a prediction carried onto a roof
  // or a canopy (its ground hidden for a few cells) drops to the lowest dense level beneath it.
  const float drop = lowerSurface(n);
  if (drop < 0.f) {
    for (std::size_t i = 0; i < n; ++i) uz_[i] -= drop;
    p.c += drop;
  }
  std::fill(counts_.begin(), counts_.end(), 0u);
  // Every kernel gives the same counts. The bit-sliced ones cost a fixed flush per call, which a
  // cell of a few dozen points does not repay: those vote with the portable kernel.
  VoteKernel kernel = settings_.vote.kernel;
  if (kernel == VoteKernel::Auto && n < detail::kSmallCell) kernel = VoteKernel::Portable;
  detail::vote(kernel, cell_space_.geometry(), VotePoints{ux_.data(), uy_.data(), uz_.data(), n},
               counts_.data());
  // Ground may rise above its prediction by `above`, more the longer it has not been seen.
  const double above = dec.above + s.age * layout_.ringWidth(layout_.ringOf(c)) *
                                       std::tan(settings_.vote.angle_step);
  const int max_bin =
      static_cast<int>(std::floor((above + settings_.vote.below) / settings_.vote.bin_size)) - 1;
  const detail::SurfacePick pick =
      detail::pickLowestSurface(cell_space_, counts_.data(), max_bin,
                                static_cast<std::uint32_t>(dec.min_support), dec.support_share);
  detail::SurfaceFit fit;
  const double max_slope = std::tan(settings_.vote.angle_range + settings_.vote.angle_step);
  if (!detail::refineSurface(cell_space_, pick, ux_.data(), uy_.data(), uz_.data(), n, dec.fit_band,
                             max_slope, fit) ||
      fit.inliers < dec.min_support) {
    return;
  }
  g.roughness = fit.rms;
  // Vegetation: a lowest "surface" whose points scatter about it is foliage, not the ground.
  if (fit.rms > dec.max_roughness) return;
  // Back to the levelled frame: z = prediction(x, y) + alpha u + beta v + gamma (the prediction as
  // dropped above, if it was).
  HeightPlane plane{p.a + fit.alpha, p.b + fit.beta,
                    p.c + fit.gamma - fit.alpha * centre.x() - fit.beta * centre.y()};
  // Ground continues the ground it was predicted from: at their boundary it may rise by a curb, not
  // by the foot of a car's side or a wall that the slab happened to cut.
  if (s.source != PolarZoneLayout::kNoCell) {
    const Eigen::Vector2d m = 0.5 * (centre + layout_.centre(s.source));
    if (plane.at(m.x(), m.y()) - p.at(m.x(), m.y()) > dec.max_rise) return;
  }
  g.plane = plane;
  g.has_plane = true;
  g.observed = true;
  g.ground_points = static_cast<std::uint32_t>(fit.inliers);  // recounted in labelPoints()
}

}  // namespace pcl_terrain
