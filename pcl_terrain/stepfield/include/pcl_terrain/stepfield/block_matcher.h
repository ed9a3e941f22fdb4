#pragma once
/// \file block_matcher.h
/// \brief Brute-force matching of two block terrain models on their cell grids (seed 003, III B).

#include <pcl_terrain/stepfield/block_terrain_model.h>
#include <pcl_terrain/stepfield/grid_pose.h>
#include <pcl_terrain/stepfield/planar_pose.h>

#include <Eigen/Core>

#include <cstddef>
#include <functional>
#include <vector>

namespace pcl_terrain {

/// \brief Penalty [m] added to a match's score for the robot motion the match implies: the
/// motion of the new robot frame in the reference (previous robot) frame. Must be finite and >= 0;
/// smaller is more plausible.
using MotionPrior = std::function<double(const PlanarPose& motion)>;

/// \brief Default penalty of amountOfMotionPrior() per metre of implied translation [m/m].
constexpr double kDefaultMotionCostPerMetre = 0.05;
/// \brief Default penalty of amountOfMotionPrior() per radian of implied yaw [m/rad].
constexpr double kDefaultMotionCostPerRadian = 0.01;

/// \brief The seed's "weighted by the amount of motion": per_metre * distance + per_radian * |yaw|
/// [m]. Defaults 0.05 m/m and 0.01 m/rad: below the ~0.1 m mean height difference of a wrong
/// placement on a random stepfield, yet enough to reject a chance match of 6-8 blocks half a metre
/// away (in the sim traverses 0.01 m/m left such matches within 4 mm of the right one: the
/// blocks a frame keeps are mostly the tall posts, so chance matches are far likelier than 1/5 per
/// block).
MotionPrior amountOfMotionPrior(double per_metre = kDefaultMotionCostPerMetre,
                                double per_radian = kDefaultMotionCostPerRadian);

/// \brief A motion model's prior: per_metre * |translation - predicted| + per_radian * |yaw -
/// predicted yaw| [m].
MotionPrior predictedMotionPrior(const PlanarPose& predicted, double per_metre = 0.01,
                                 double per_radian = 0.01);

/// \brief Best placement of a new model on an old one, with the figures that say how good it is.
///
/// Placement: new cell (a, b) lies on old cell rotateCell(a, b, rotation) + shift.
struct BlockMatch {
  /// \brief some placement had the minimum overlap; the rest is meaningless otherwise
  bool valid = false;
  int rotation = 0;  ///< \brief quarter turns (0..3) of the new grid's indices
  /// \brief cell translation after the rotation [cells]
  Eigen::Vector2i shift = Eigen::Vector2i::Zero();
  /// \brief mean |(h_new - mean_new) - (h_old - mean_old)| over the overlap [m]
  double score = 0.0;
  double cost = 0.0;  ///< \brief score + motion prior penalty [m]; the match minimises it
  /// \brief cost of the second best placement - cost [m]; +inf if there is none
  double margin = 0.0;
  /// \brief mean_old - mean_new over the overlap [m]: add to new heights
  double height_offset = 0.0;
  std::size_t overlap = 0;     ///< \brief blocks present in both models under the placement
  std::size_t placements = 0;  ///< \brief placements scored (with the minimum overlap)
  PlanarPose pose;    ///< \brief new robot frame in the old blocks' frame (from the two grid poses)
  PlanarPose motion;  ///< \brief new robot frame in the reference frame (what the prior saw)
};

/// \brief Index of cell (a, b) after turning the grid by quarter_turns * 90 deg about its origin
/// (one turn maps (a, b) to (-b - 1, a)).
Eigen::Vector2i rotateCell(int a, int b, int quarter_turns);

/// \brief Pose of the new frame in the old frame implied by a cell placement and the two grids
/// (old_grid in the old frame, new_grid in the new frame). Exact up to the grids' detection error.
PlanarPose poseFromPlacement(const GridPose& old_grid, const GridPose& new_grid, int rotation,
                             const Eigen::Vector2i& shift);

/// \brief Tries every integer cell translation with the minimum overlap, for each of the 4 grid
/// rotations, and keeps the placement of least cost (seed 003, III B). Only Block::a, b and height
/// are read: pass the blocks of one grid per model.
class BlockMatcher {
 public:
  /// \brief Matcher with amountOfMotionPrior() and the default overlap limits.
  BlockMatcher();
  /// \brief Fewest overlapping blocks a placement needs (default 6); throws if 0. An SR-3000 frame
  /// of a Red stepfield keeps only 11-55 blocks (tall posts hide the rest) and a frame may share as
  /// few as 6 with the map; chance matches of so few blocks are left to the motion prior and the
  /// map's margin test.
  void setMinOverlap(std::size_t n);
  /// \brief Fewest overlapping blocks a placement needs.
  std::size_t getMinOverlap() const { return min_overlap_; }
  /// \brief Fewest overlapping blocks as a fraction of the smaller model (default 0.3); throws
  /// outside [0, 1].
  void setMinOverlapFraction(double f);
  /// \brief Fewest overlapping blocks as a fraction of the smaller model.
  double getMinOverlapFraction() const { return min_overlap_fraction_; }
  /// \brief Motion prior; throws std::invalid_argument if empty.
  void setPrior(MotionPrior prior);
  /// \brief Motion prior.
  const MotionPrior& getPrior() const { return prior_; }

  /// \brief Best placement of new_blocks (grid new_grid, new robot frame) on old_blocks (grid
  /// old_grid, in the old frame). reference: pose of the previous robot frame in the old frame
  /// (identity when the old blocks are the previous frame's). valid is false if either model is
  /// empty or no placement reaches the minimum overlap. Throws std::runtime_error naming the
  /// prior if it returns a negative or non-finite penalty.
  BlockMatch match(const std::vector<Block>& old_blocks, const GridPose& old_grid,
                   const std::vector<Block>& new_blocks, const GridPose& new_grid,
                   const PlanarPose& reference = PlanarPose{}) const;

 private:
  std::size_t min_overlap_ = 6;
  double min_overlap_fraction_ = 0.3;
  MotionPrior prior_;
};

}  // namespace pcl_terrain
