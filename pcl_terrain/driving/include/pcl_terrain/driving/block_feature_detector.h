#pragma once
/// \file block_feature_detector.h
/// \brief A block feature detector (seed 003, III C): a region around the robot and a pattern over
/// the blocks in it, reporting present/absent and the blocks that triggered it.
///
/// Frame: blocks are in the CURRENT robot frame (REP-103: x forward, y left, metres; heights
/// above the robot's ground). Regions are in robot-relative cells: a block belongs to a region
/// if its centre (x / cell, y / cell) lies in [forward[0], forward[1]) x [left[0], left[1]).
/// Neighbours, lines and runs use the blocks' grid indices (a, b) within one grid; the grid axis
/// closer to the robot's x is "along the direction of travel".

#include <pcl_terrain/common/enum_names.h>
#include <pcl_terrain/stepfield/block_terrain_model.h>

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace pcl_terrain {

/// \brief Rectangle around the robot in robot-relative cells (half-open ranges of block centres).
struct BlockRegion {
  double forward_min = 0.0;  ///< \brief nearest x of the region [cells]
  double forward_max = 0.0;  ///< \brief farthest x (exclusive) [cells]
  double left_min = 0.0;     ///< \brief rightmost y (negative = right of the robot) [cells]
  double left_max = 0.0;     ///< \brief leftmost y (exclusive) [cells]

  /// \brief Whether a point (x, y) [m] lies in the region for cells of side `cell` [m]; a point
  /// within 1e-9 cells of a bound counts as on it (in at the min, out at the max).
  bool contains(double x, double y, double cell) const;
  /// \brief Area of the region [cells^2]: the number of block positions it holds on an aligned
  /// grid.
  double area() const { return (forward_max - forward_min) * (left_max - left_min); }
};

/// \brief The robot's footprint in robot-relative cells (where the blocks "under the robot" are).
struct RobotFootprint {
  double length_cells = 5.0;  ///< \brief extent along x [cells]
  double width_cells = 4.0;   ///< \brief extent along y [cells]
  /// \brief x of the footprint centre from the frame origin [cells]
  double centre_forward_cells = 0.0;

  /// \brief The footprint as a region.
  BlockRegion region() const;
};

/// \brief Pattern types; each uses only the thresholds named in its comment.
enum class BlockPattern {
  /// \brief a region block >= min_rise [m] above every observed 8-neighbour (>= min_neighbours of
  /// them)
  TallBlock,
  /// \brief a region block >= min_rise [m] below every observed 8-neighbour (>= min_neighbours of
  /// them)
  Hole,
  /// \brief along `axis`, a run of low (height < low_height [m]) or missing positions between two
  /// observed non-low region blocks, run length in [min_cells, max_cells]
  Gap,
  /// \brief >= min_length consecutive region blocks along travel, each >= min_rise [m] above both
  /// lateral neighbours; only if the grid axis is within max_angle_deg of x
  Ridge,
  Rut,  ///< \brief as Ridge, each block >= min_rise [m] below both lateral neighbours
  /// \brief any region block higher than min_height [m] above the robot's ground (about to hit the
  /// side)
  HighBlock,
  /// \brief mean region height - mean height under the robot >= min_step [m] (>= min_blocks region
  /// blocks)
  StepUp,
  /// \brief mean height under the robot - mean region height >= min_step [m] (>= min_blocks region
  /// blocks)
  StepDown,
  Unobserved,  ///< \brief share of the region's positions without a (confident) block >= min_share
};

/// \brief Axis of a Gap run.
enum class BlockAxis { Forward, Left };

/// \brief The pattern names of detector files.
constexpr auto enumNameTable(BlockPattern) {
  return makeEnumNames<BlockPattern>("block pattern", "unknown",
                                     {"tall_block", "hole", "gap", "ridge", "rut", "high_block",
                                      "step_up", "step_down", "unobserved"});
}

/// \brief The result of one detector.
struct BlockFeature {
  std::string name;      ///< \brief the detector's name (the feature name in rules)
  bool present = false;  ///< \brief whether the pattern was found
  std::vector<std::size_t>
      blocks;  ///< \brief indices into the input blocks that triggered it, ascending
};

/// \brief One detector: name, region, pattern and thresholds (all data, see DetectorSet for the
/// file).
struct BlockFeatureDetector {
  std::string name;                                ///< \brief feature name, [a-z0-9_]+
  BlockPattern pattern = BlockPattern::TallBlock;  ///< \brief what to look for
  BlockRegion region;                              ///< \brief where to look [cells]
  double min_rise = 0.08;               ///< \brief TallBlock/Hole/Ridge/Rut: height difference [m]
  int min_neighbours = 3;               ///< \brief TallBlock/Hole: fewest observed neighbours
  BlockAxis axis = BlockAxis::Forward;  ///< \brief Gap: direction of the run
  double low_height = -0.05;  ///< \brief Gap: a block lower than this [m] is part of a gap
  int min_cells = 1;          ///< \brief Gap: shortest run [cells]
  /// \brief Gap: longest run [cells] (e.g. the robot's length - 1: it can bridge it)
  int max_cells = 4;
  bool missing_is_low = true;  ///< \brief Gap: positions without a block count as low
  int min_length = 3;          ///< \brief Ridge/Rut: fewest consecutive blocks
  /// \brief Ridge/Rut: largest angle between the grid axis and x [deg]
  double max_angle_deg = 30.0;
  double min_height = 0.15;  ///< \brief HighBlock: height above the robot's ground [m]
  double min_step = 0.08;    ///< \brief StepUp/StepDown: mean height difference [m]
  int min_blocks = 1;        ///< \brief StepUp/StepDown: fewest region blocks
  double min_share = 0.5;    ///< \brief Unobserved: share of missing positions in [0, 1]

  /// \brief Runs the detector. `use[i]` false hides block i (low confidence); `cell` [m] scales
  /// the region; `footprint` gives the blocks under the robot (StepUp/StepDown).
  BlockFeature detect(const std::vector<Block>& blocks, const std::vector<bool>& use, double cell,
                      const RobotFootprint& footprint) const;
};

}  // namespace pcl_terrain
