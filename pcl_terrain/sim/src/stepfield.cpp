#include <pcl_terrain/sim/random.h>
#include <pcl_terrain/sim/stepfield.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace pcl_terrain::sim {

float Stepfield::height(int i, int j) const {
  if (i < 0 || j < 0 || i >= nx || j >= ny) return 0.f;
  return heights[static_cast<std::size_t>(j) * nx + i];
}

Eigen::Vector2f Stepfield::cellCentre(int i, int j) const {
  const float lx = (i + 0.5f) * cell, ly = (j + 0.5f) * cell;
  const float c = std::cos(yaw), s = std::sin(yaw);
  return origin + Eigen::Vector2f(c * lx - s * ly, s * lx + c * ly);
}

std::optional<std::pair<int, int>> Stepfield::cellAt(float x, float y) const {
  const float c = std::cos(yaw), s = std::sin(yaw);
  const float rx = x - origin.x(), ry = y - origin.y();
  const float lx = c * rx + s * ry, ly = -s * rx + c * ry;
  const int i = static_cast<int>(std::floor(lx / cell)),
            j = static_cast<int>(std::floor(ly / cell));
  if (i < 0 || j < 0 || i >= nx || j >= ny) return std::nullopt;
  return std::make_pair(i, j);
}

float Stepfield::maxHeight() const {
  return heights.empty() ? 0.f : *std::max_element(heights.begin(), heights.end());
}

float Stepfield::maxNeighbourStep(int i, int j) const {
  const float h = height(i, j);
  float step = 0.f;
  for (auto [di, dj] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}})
    step = std::max(step, std::abs(h - height(i + di, j + dj)));  // outside the grid is ground, 0
  return step;
}

void StepfieldSpec::validate() const {
  if (nx <= 0 || ny <= 0) throw std::invalid_argument("stepfield: grid size must be positive");
  if (!(cell > 0.f))
    throw std::invalid_argument("stepfield: cell size must be positive, got " +
                                std::to_string(cell));
  if (levels.empty()) throw std::invalid_argument("stepfield: no height levels");
  for (float l : levels)
    if (!(l >= 0.f) || !std::isfinite(l))
      throw std::invalid_argument("stepfield: negative height level " + std::to_string(l));
}

Stepfield makeRandomStepfield(const StepfieldSpec& spec, std::uint64_t seed) {
  spec.validate();
  Stepfield f;
  f.origin = spec.origin;
  f.yaw = spec.yaw;
  f.cell = spec.cell;
  f.nx = spec.nx;
  f.ny = spec.ny;
  f.heights.resize(static_cast<std::size_t>(spec.nx) * spec.ny);
  Rng rng(seed, 0x57E9u);
  for (float& h : f.heights) h = spec.levels[rng.below(spec.levels.size())];
  return f;
}

}  // namespace pcl_terrain::sim
