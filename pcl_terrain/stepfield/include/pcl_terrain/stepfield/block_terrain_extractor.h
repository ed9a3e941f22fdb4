#pragma once
/// \file block_terrain_extractor.h
/// \brief One range frame to a block terrain model: level, preprocess, find grids, blocks (seed
/// 003, III A-B).

#include <pcl_terrain/common/angles.h>
#include <pcl_terrain/common/range_image_preprocessor.h>
#include <pcl_terrain/common/sensor_mount.h>
#include <pcl_terrain/common/status.h>
#include <pcl_terrain/stepfield/block_terrain_model.h>
#include <pcl_terrain/stepfield/grid_radon_segmenter.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <memory>
#include <string>
#include <vector>

namespace pcl_terrain {

/// \brief Settings of the frame -> blocks step (defaults: the seed's 6 mm heightfield, 90 mm
/// blocks).
struct BlockExtractionSettings {
  SensorMount mount;  ///< \brief where the sensor sits on the robot (common/sensor_mount.h)
  /// \brief Robot: the cloud is already levelled, floor at z = 0
  CloudFrame input_frame = CloudFrame::Sensor;
  bool preprocess = true;            ///< \brief mask / mixed pixels / smoothing on organised clouds
  RangeImageSettings range_image;    ///< \brief the clean-up of organised clouds
  double heightfield_cell = 0.006;   ///< \brief heightfield cell [m]
  double grid_cell = 0.09;           ///< \brief block side [m]
  double theta_step = deg2rad(1.0);  ///< \brief grid angle step [rad]
  double edge_threshold = 0.025;     ///< \brief minimum Sobel strength of an edge [m]
  int max_grids = 3;                 ///< \brief most grids to look for
  std::size_t min_block_support = 40;  ///< \brief fewest observed heightfield cells per block
  double max_spread = 0.03;            ///< \brief largest height spread of a block [m]
  /// \brief Throws std::invalid_argument naming the setting: an impossible mount or clean-up
  /// (their own validate()), non-finite or non-positive cells and step, non-finite thresholds,
  /// max_grids < 1.
  void validate() const;
};

/// \brief What one frame gave. status is InsufficientData (with a reason) when no grid was found;
/// then grids and blocks are empty. Blocks are in the robot frame (x forward, y left, z up, heights
/// above the robot's ground), sorted by (grid, a, b).
struct BlockExtraction {
  Status status = Status::InsufficientData;  ///< \brief Ok: at least one grid found
  /// \brief why not: "no finite points", "no edges in the heightfield", "no grid found"
  std::string reason;
  /// \brief At least one grid was found.
  bool found() const { return status == Status::Ok; }
  std::vector<GridHypothesis> grids;  ///< \brief grids in the robot frame, strongest first
  std::vector<Block> blocks;          ///< \brief blocks of every grid (Block::grid indexes grids)
  // With keepMaps(true): what the pictures are drawn from (null when the pipeline stopped before
  // them).
  std::shared_ptr<const Heightfield> heightfield;  ///< \brief heightfield of the frame
  std::shared_ptr<const EdgeImage> edges;          ///< \brief masked Sobel edges
  GridRadonTransform::ConstPtr transform;          ///< \brief first-pass accumulator
};

/// \brief The frame -> blocks pipeline shared by pcl_terrain_stepfield, pcl_terrain_map and the
/// tests.
///
/// Input: a cloud in the sensor frame (organised or not). Organised clouds go through
/// RangeImagePreprocessor (which also puts them into the robot frame) when preprocess is set;
/// others are only transformed by the mount into the robot frame (the floor at z = 0). A cloud
/// given in the robot frame (input_frame) is used as it is: the clean-up works along the sensor's
/// rays, which a levelled cloud no longer has. Then GridRadonSegmenter, and BlockTerrainModel per
/// grid.
class BlockTerrainExtractor {
 public:
  /// \brief Extractor with default settings.
  BlockTerrainExtractor() = default;
  /// \brief Extractor with the given settings; throws std::invalid_argument for impossible ones
  /// (BlockExtractionSettings::validate()).
  explicit BlockTerrainExtractor(const BlockExtractionSettings& settings);
  /// \brief The settings.
  const BlockExtractionSettings& settings() const { return settings_; }
  /// \brief Keep copies of the heightfield, edges and accumulator in the result (default false).
  void setKeepMaps(bool keep) { keep_maps_ = keep; }
  /// \brief True if the maps are kept.
  bool getKeepMaps() const { return keep_maps_; }

  /// \brief Run the pipeline on one frame. An empty or all-NaN cloud gives InsufficientData with a
  /// reason (no exception).
  BlockExtraction extract(const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& cloud) const;

 private:
  BlockExtractionSettings settings_;
  bool keep_maps_ = false;
};

}  // namespace pcl_terrain
