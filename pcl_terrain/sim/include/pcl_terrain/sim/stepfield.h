#pragma once
/// \file stepfield.h
/// \brief A NIST-style random stepfield: a grid of square posts of one cell size, with its ground
/// truth.

#include <Eigen/Core>

#include <cstdint>
#include <optional>
#include <vector>

namespace pcl_terrain::sim {

/// \brief Posts on a square grid, as built and as ground truth for the stepfield model.
///
/// Cell (i, j) covers local [i*cell, (i+1)*cell) x [j*cell, (j+1)*cell); local x runs along the
/// grid's first axis, rotated by `yaw` about world z, with the grid corner at `origin`.
struct Stepfield {
  /// \brief world x, y of the grid corner (cell 0,0) [m]
  Eigen::Vector2f origin = Eigen::Vector2f::Zero();
  float yaw = 0.f;     ///< \brief grid angle: rotation of the grid's x axis from world x [rad]
  float cell = 0.09f;  ///< \brief post width = grid pitch [m] (default 90 mm)
  float base_z = 0.f;  ///< \brief world z of the ground the posts stand on [m]
  int nx = 0;          ///< \brief cells along the grid's x [count]
  int ny = 0;          ///< \brief cells along the grid's y [count]
  std::vector<float>
      heights;  ///< \brief post heights above base_z, row-major heights[j*nx + i] [m]

  /// \brief Height of post (i, j) above base_z [m]; 0 outside the grid.
  float height(int i, int j) const;
  /// \brief World x, y of the centre of cell (i, j) [m].
  Eigen::Vector2f cellCentre(int i, int j) const;
  /// \brief The cell containing world (x, y), if inside the grid.
  std::optional<std::pair<int, int>> cellAt(float x, float y) const;
  /// \brief Tallest post [m].
  float maxHeight() const;
  /// \brief Largest height difference to a 4-neighbour (or to the ground at the border) [m].
  float maxNeighbourStep(int i, int j) const;
};

/// \brief How to draw a random stepfield.
struct StepfieldSpec {
  int nx = 16, ny = 16;  ///< \brief grid size [cells]
  float cell = 0.09f;    ///< \brief cell size [m]
  std::vector<float> levels{0.05f, 0.1f, 0.2f, 0.3f,
                            0.4f};       ///< \brief possible post heights [m] (seed 003 Table I)
  float yaw = 0.f;                       ///< \brief grid angle [rad]
  Eigen::Vector2f origin{1.0f, -0.72f};  ///< \brief grid corner, world [m]
  /// \brief Throws std::invalid_argument for sizes <= 0, no levels or a negative level.
  void validate() const;
};

/// \brief Draws each post's height uniformly from spec.levels; deterministic for a seed.
Stepfield makeRandomStepfield(const StepfieldSpec& spec, std::uint64_t seed);

}  // namespace pcl_terrain::sim
