#pragma once
/// \file block_terrain_map.h
/// \brief A map of stepfield blocks merged from many frames, and the robot's motion from matching
/// (seed 003, III B).

#include <pcl_terrain/common/enum_names.h>
#include <pcl_terrain/stepfield/block_matcher.h>
#include <pcl_terrain/stepfield/height_levels.h>
#include <pcl_terrain/stepfield/map_block_point.h>

#include <pcl/point_cloud.h>
#include <pcl_terrain/stepfield/block_terrain_model.h>
#include <pcl_terrain/stepfield/grid_pose.h>
#include <pcl_terrain/stepfield/planar_pose.h>

#include <cstddef>
#include <map>
#include <utility>
#include <vector>

namespace pcl_terrain {

/// \brief A map block with how much to trust it.
struct MapBlock {
  Block block;  ///< \brief centre, height, cell, theta, (a, b) in the frame asked for
  /// \brief agreeing / observations * min(1, observations / 3), in [0, 1]
  double confidence = 0.0;
  int observations = 0;  ///< \brief frames that saw the block
  /// \brief of those, frames that agreed (within the tolerance) with the current estimate (reset to
  /// 1 when a disagreeing observation replaced the estimate)
  int agreeing = 0;
  int last_seen = 0;  ///< \brief index of the last frame that saw it (0 = first update)
};

/// \brief What one update did.
enum class MapUpdateStatus {
  Initialised,  ///< first frame with blocks: the map starts in its robot frame
  Merged,       ///< matched and merged; motion known
  NoBlocks,     ///< the frame had no blocks of the grid: no motion estimate, map unchanged
  NoOverlap,    ///< no placement reached the minimum overlap: no motion estimate, map unchanged
  Poor,         ///< best score above the limit: flagged, map unchanged
  Ambiguous     ///< margin to the second best below the limit: flagged, map unchanged
};

/// \brief The names of the map update statuses in JSON records.
constexpr auto enumNameTable(MapUpdateStatus) {
  return makeEnumNames<MapUpdateStatus>(
      "map update status", "unknown",
      {"initialised", "merged", "no_blocks", "no_overlap", "poor", "ambiguous"});
}

/// \brief Result of BlockTerrainMap::update().
struct MapUpdate {
  MapUpdateStatus status = MapUpdateStatus::NoBlocks;  ///< \brief what happened
  bool motion_known = false;                           ///< \brief true for Initialised and Merged
  /// \brief new robot frame in the robot frame of the last frame with a known pose [m, rad]
  PlanarPose motion;
  PlanarPose pose;  ///< \brief robot pose in the map frame (the last known one unless motion_known)
  BlockMatch match;  ///< \brief the match's figures (valid false for Initialised and NoBlocks)
  std::size_t merged = 0;  ///< \brief frame blocks merged into existing map blocks
  std::size_t added = 0;   ///< \brief frame blocks that created map blocks
  int frame = 0;           ///< \brief index of this update (0 = first call)
};

/// \brief Limits of BlockTerrainMap.
struct BlockTerrainMapSettings {
  /// \brief |observation - estimate| counted as agreeing [m] (half the 50 mm level gap)
  double agreement_tolerance = 0.025;
  double max_score = 0.03;    ///< \brief largest match score accepted [m]
  double min_margin = 0.005;  ///< \brief smallest margin to the second best placement accepted [m]
  /// \brief Only map blocks within this distance of the last known robot pose are matched [m]; 0 =
  /// all. Keeps the matching cost bounded as the map grows (the SR-3000 sees < 2.5 m ahead) and far
  /// ground out of the search for repeats; the blocks stay in the map.
  double match_radius = 4.0;
  /// \brief Throws std::invalid_argument naming a limit that is negative or not finite.
  void validate() const;
};

/// \brief Block terrain map in the map frame (the robot frame of the first frame with blocks).
///
/// Every frame's blocks are matched against the whole map (not the previous frame), so the pose
/// error is each frame's grid detection error and does not accumulate while the map is in view.
/// Merge, per block, with the observation's height after the match's height offset and its
/// heightfield support as weight: an observation within agreement_tolerance refines the
/// support-weighted mean; a disagreeing one subtracts its weight from the estimate's and, if it
/// outweighs what is left, replaces the estimate (a weighted majority vote, so one bad frame never
/// leaves a height between two levels). Blocks out of view (including under the robot) stay.
class BlockTerrainMap {
 public:
  /// \brief Empty map; throws std::invalid_argument for impossible limits
  /// (BlockTerrainMapSettings::validate()).
  explicit BlockTerrainMap(const BlockTerrainMapSettings& settings = BlockTerrainMapSettings{});
  /// \brief The limits.
  const BlockTerrainMapSettings& settings() const { return settings_; }
  /// \brief The matcher (set its prior and overlap limits here).
  BlockMatcher& matcher() { return matcher_; }
  /// \brief The matcher.
  const BlockMatcher& matcher() const { return matcher_; }

  /// \brief Match the blocks of grid `grid_index` (Block::grid) of a new frame, whose pose in the
  /// frame's robot frame is `grid`, against the map, and merge them if the match is accepted.
  MapUpdate update(const std::vector<Block>& blocks, const GridPose& grid, int grid_index = 0);

  /// \brief All map blocks expressed in the current robot frame (centre, theta, (a, b) of the map
  /// grid as seen from the robot), sorted by (a, b).
  std::vector<MapBlock> blocksInRobotFrame() const;
  /// \brief All map blocks in the map frame, sorted by (a, b).
  std::vector<MapBlock> blocksInMapFrame() const;
  /// \brief The map as a cloud of block centres (map frame, z = height) with height, nearest level,
  /// confidence and observations; sorted like blocksInMapFrame().
  pcl::PointCloud<MapBlockPoint> toCloud(const HeightLevels& levels) const;
  /// \brief Current robot pose in the map frame (identity before the first frame).
  const PlanarPose& pose() const { return pose_; }
  /// \brief The map's grid in the map frame.
  const GridPose& grid() const { return grid_; }
  /// \brief Number of map blocks.
  std::size_t size() const { return cells_.size(); }
  /// \brief True before the first frame with blocks.
  bool empty() const { return cells_.empty(); }
  /// \brief Updates so far (frames given to update()).
  int frames() const { return frames_; }
  /// \brief Forget everything.
  void clear();

 private:
  struct Cell {
    double weight = 0.0;  // evidence for the estimate: agreeing supports minus disagreeing ones
    double height = 0.0;  // weighted mean [m], map frame
    double spread = 0.0;  // of the last observation [m]
    std::size_t support = 0;
    int observations = 0, agreeing = 0, last_seen = 0;
  };
  void merge(const std::vector<Block>& blocks, int grid_index, int rotation,
             const Eigen::Vector2i& shift, double height_offset, MapUpdate& result);
  std::vector<Block> mapBlocks(double radius) const;
  MapBlock toMapBlock(const Cell& c, const Eigen::Vector2d& centre, const GridPose& grid,
                      const Eigen::Vector2i& ab) const;

  BlockTerrainMapSettings settings_;
  BlockMatcher matcher_;
  GridPose grid_;
  PlanarPose pose_;
  std::map<std::pair<int, int>, Cell> cells_;
  int frames_ = 0;
};

}  // namespace pcl_terrain
