// After every cell has its surface: neighbours compared at their shared boundary (isolated raised
// surfaces are not ground, height changes are steps), then each cell's class and passability.
#include "pcl_terrain/ground/ground_segmenter.h"

#include <algorithm>
#include <cmath>

namespace pcl_terrain {

namespace {
constexpr int kShadowRings = 3;  // empty rings a step to the next ground may cross

// Height difference of two cells' planes at the midpoint of their centres (on their boundary) [m].
double stepBetween(const PolarZoneLayout& layout, const GroundCell& a, std::uint32_t ca,
                   const GroundCell& b, std::uint32_t cb) {
  const Eigen::Vector2d m = 0.5 * (layout.centre(ca) + layout.centre(cb));
  return a.plane.at(m.x(), m.y()) - b.plane.at(m.x(), m.y());
}
}  // namespace

void GroundSegmenter::checkNeighbours() {
  const double max_jump = settings_.decision.max_jump;
  // Decide first, apply after: the verdict on one cell must not depend on the order of the others.
  rejected_.clear();
  for (std::uint32_t c = 0; c < layout_.numCells(); ++c) {
    const GroundCell& g = grid_.cells[c];
    if (!g.observed) continue;
    layout_.neighbours(c, neighbour_scratch_);
    int seen = 0, lower = 0;
    for (const std::uint32_t k : neighbour_scratch_) {
      const GroundCell& o = grid_.cells[k];
      if (!o.observed) continue;
      ++seen;
      lower += stepBetween(layout_, g, c, o, k) > max_jump;
    }
    // Higher than every neighbour that has ground: a roof, a wall top, a car's bonnet.
    if (seen >= 2 && lower == seen) rejected_.push_back(c);
  }
  for (const std::uint32_t c : rejected_) {
    GroundCell& g = grid_.cells[c];
    g.observed = false;
    g.has_plane = false;
  }
  rejectRaisedIslands();
}

void GroundSegmenter::rejectRaisedIslands() {
  // The same test for groups of cells: cells whose ground continues across their boundary
  // (|step| <= island_step) form one surface; a surface that steps down to every observed cell
  // around it is the top of something (a roof, a bridge deck, a container), not ground. The
  // surface the sensor stands on is never one: it may be a deck the vehicle drives on.
  const double island_step = settings_.decision.island_step;
  if (island_step <= 0.0) return;
  const std::uint32_t n = static_cast<std::uint32_t>(layout_.numCells());
  island_parent_.resize(n);
  for (std::uint32_t c = 0; c < n; ++c) island_parent_[c] = c;
  auto find = [this](std::uint32_t c) {
    while (island_parent_[c] != c) c = island_parent_[c] = island_parent_[island_parent_[c]];
    return c;
  };
  int nearest_ring = layout_.numRings();
  for (std::uint32_t c = 0; c < n; ++c) {
    const GroundCell& g = grid_.cells[c];
    if (!g.observed) continue;
    nearest_ring = std::min(nearest_ring, layout_.ringOf(c));
    layout_.neighbours(c, neighbour_scratch_);
    for (const std::uint32_t k : neighbour_scratch_) {
      if (k <= c || !grid_.cells[k].observed) continue;
      if (std::abs(stepBetween(layout_, g, c, grid_.cells[k], k)) <= island_step) {
        const std::uint32_t a = find(c), b = find(k);
        if (a != b) island_parent_[std::max(a, b)] = std::min(a, b);  // order-independent roots
      }
    }
  }
  island_outside_.assign(n, 0);
  island_down_.assign(n, 0);
  island_near_.assign(n, 0);
  for (std::uint32_t c = 0; c < n; ++c) {
    const GroundCell& g = grid_.cells[c];
    if (!g.observed) continue;
    const std::uint32_t r = find(c);
    if (layout_.ringOf(c) == nearest_ring) island_near_[r] = 1;
    layout_.neighbours(c, neighbour_scratch_);
    for (const std::uint32_t k : neighbour_scratch_) {
      if (!grid_.cells[k].observed || find(k) == r) continue;
      ++island_outside_[r];
      island_down_[r] += stepBetween(layout_, g, c, grid_.cells[k], k) > island_step;
    }
  }
  for (std::uint32_t c = 0; c < n; ++c) {
    GroundCell& g = grid_.cells[c];
    if (!g.observed) continue;
    const std::uint32_t r = find(c);
    if (island_near_[r] || island_outside_[r] < 2 || island_down_[r] != island_outside_[r])
      continue;
    g.observed = false;
    g.has_plane = false;
  }
}

void GroundSegmenter::classifyCells() {
  const GroundDecisionSettings& dec = settings_.decision;
  for (std::uint32_t c = 0; c < layout_.numCells(); ++c) {
    GroundCell& g = grid_.cells[c];
    g.step = 0.0;
    g.incline = g.observed ? g.plane.incline() : 0.0;
    if (g.observed) {
      layout_.neighbours(c, neighbour_scratch_);
      for (const std::uint32_t k : neighbour_scratch_) {
        const GroundCell& o = grid_.cells[k];
        if (!o.observed) continue;
        const double step = stepBetween(layout_, g, c, o, k);
        if (std::abs(step) > std::abs(g.step)) g.step = step;
      }
      // A drop hides the ground right beyond it (no returns): the step is to the next ground seen
      // across the shadow, outward or inward, a few rings at most.
      for (const bool outward : {true, false}) {
        std::uint32_t k = c;
        for (int hop = 0; hop < kShadowRings; ++hop) {
          k = outward ? layout_.outerNeighbour(k) : layout_.innerNeighbour(k);
          if (k == PolarZoneLayout::kNoCell || grid_.cells[k].points > 0) break;
        }
        if (k == PolarZoneLayout::kNoCell || k == c || !grid_.cells[k].observed) continue;
        const double step = stepBetween(layout_, g, c, grid_.cells[k], k);
        if (std::abs(step) > std::abs(g.step)) g.step = step;
      }
    }
    if (g.points < dec.min_points) {
      g.cell_class = GroundCellClass::Unknown;
      g.passable = false;
    } else if (!g.observed || g.blocking_points >= dec.obstacle_points) {
      g.cell_class = GroundCellClass::Obstacle;
      g.passable = false;
    } else if (std::abs(g.step) > dec.step_min) {
      g.cell_class = GroundCellClass::Step;
      g.passable = std::abs(g.step) <= dec.limits.max_step && g.incline <= dec.limits.max_incline;
    } else if (g.incline >= dec.ramp_min_incline) {
      g.cell_class = GroundCellClass::Ramp;
      g.passable = g.incline <= dec.limits.max_incline;
    } else {
      g.cell_class = GroundCellClass::Floor;
      g.passable = true;
    }
  }
}

void GroundSegmenter::planesToRobotFrame() {
  // Levelled frame (origin at the sensor) -> robot frame (the ground under the sensor at z = 0):
  // z_r = z + h, x_r = x + forward, so c_r = c + h - a forward.
  const double forward = settings_.mount.forward;
  for (GroundCell& g : grid_.cells) g.plane.c += sensor_height_ - g.plane.a * forward;
}

}  // namespace pcl_terrain
