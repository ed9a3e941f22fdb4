#pragma once
// A drive through pcl_terrain_map: each frame goes through the block extraction, the block map,
// the feature detectors and the rules, in order; the map carries over from frame to frame.
#include "operator_files.h"

#include <pcl_terrain/driving/detector_set.h>
#include <pcl_terrain/driving/ripple_down_rules.h>
#include <pcl_terrain/stepfield/block_terrain_extractor.h>
#include <pcl_terrain/stepfield/block_terrain_map.h>

#include <optional>
#include <string>
#include <vector>

namespace pcl_terrain::apps {

/// What one frame gave. status "ok" (even without blocks: the map and the rules still decide) or
/// "error" (the file could not be read; the map is unchanged and no action is given).
struct FrameReport {
  std::string file, status, error;
  std::size_t points = 0;             // points in the file
  std::string extraction;             // "ok" or why no grid was found
  std::size_t frame_blocks = 0;       // blocks of the frame's strongest grid
  std::size_t map_blocks = 0;         // blocks in the map after the update
  FrameAttitude attitude;             // [deg] as used for levelling and as rule numbers
  std::optional<FrameOdometry> odometry;  // the robot's own motion estimate, when given
  MapUpdate update;                   // motion, pose, match figures
  std::vector<BlockFeature> features; // every detector, present or not
  std::vector<std::vector<Eigen::Vector2d>> trigger_centres;  // per feature, its blocks' centres (robot frame) [m]
  RdrCase rule_case;                  // what the rules saw
  RdrInference inference;             // action and the rules that fired
  double ms = 0.0;                    // [ms] load to action
};

/// The pipeline state of one drive.
class MapSession {
 public:
  /// extraction: sensor mount and pipeline settings (pitch and roll are the mount's: each frame's
  /// attitude is added to them); the detector set and rules must outlive the session.
  MapSession(const BlockExtractionSettings& extraction, const BlockTerrainMapSettings& map_settings,
             const DetectorSet& detectors, const RippleDownRules& rules);

  /// The matcher's priors: `without_odometry` for frames with no odometry entry, and for the others
  /// predictedMotionPrior(odometry, per_metre, per_radian) [m/m, m/rad].
  void setPriors(MotionPrior without_odometry, double odometry_per_metre, double odometry_per_radian);

  /// Runs one frame; `odometry` (motion since the previous frame) replaces the prior for its match.
  FrameReport process(const std::string& file, const FrameAttitude& attitude,
                      const std::optional<FrameOdometry>& odometry = std::nullopt);

  /// The map so far.
  const BlockTerrainMap& map() const { return map_; }
  /// The map's matcher (prior, overlap limits).
  BlockMatcher& matcher() { return map_.matcher(); }

 private:
  BlockExtractionSettings extraction_;
  BlockTerrainMap map_;
  MotionPrior prior_ = amountOfMotionPrior();
  double odometry_per_metre_ = 0.01, odometry_per_radian_ = 0.01;
  const DetectorSet& detectors_;
  const RippleDownRules& rules_;
};

/// Quality of a map update in [0, 1]: 1 - score / max_score for a merged frame (1: the placement
/// fits exactly, 0: at the acceptance limit), 0 when the motion is unknown, 1 for the first frame
/// (the map's frame is defined by it).
double motionQuality(const MapUpdate& update, const BlockTerrainMapSettings& settings);

}  // namespace pcl_terrain::apps
