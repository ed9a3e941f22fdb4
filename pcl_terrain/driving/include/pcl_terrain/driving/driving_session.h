#pragma once
/// \file driving_session.h
/// \brief A drive frame by frame (seed 003, III B-C): blocks, the block map and the robot's motion,
/// the block features around the robot and the Ripple-Down Rules' driving action, with training.

#include <pcl_terrain/common/status.h>
#include <pcl_terrain/driving/detector_set.h>
#include <pcl_terrain/driving/ripple_down_rules.h>
#include <pcl_terrain/stepfield/block_terrain_extractor.h>
#include <pcl_terrain/stepfield/block_terrain_map.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <optional>
#include <string>
#include <vector>

namespace pcl_terrain {

/// \brief Every setting of a drive (defaults: the library's tuned values, docs/STEPFIELD.md).
struct DrivingSessionSettings {
  BlockExtractionSettings extraction;  ///< \brief sensor mount and the frame -> blocks pipeline
  BlockTerrainMapSettings map;         ///< \brief matching acceptance and merging
  /// \brief fewest blocks a placement must share with the map [count]
  std::size_t min_overlap = 6;
  /// \brief seed's motion weighting [m/m]
  double motion_cost_per_metre = kDefaultMotionCostPerMetre;
  /// \brief seed's motion weighting [m/rad]
  double motion_cost_per_radian = kDefaultMotionCostPerRadian;
  double odometry_cost_per_metre = 0.01;   ///< \brief distance to the odometry's prediction [m/m]
  double odometry_cost_per_radian = 0.01;  ///< \brief distance to the odometry's prediction [m/rad]
  /// \brief Throws std::invalid_argument naming the setting (the parts' own validate(), costs < 0,
  /// min_overlap < 1).
  void validate() const;
};

/// \brief The robot body's attitude for one frame (an IMU), [rad]: it tilts the mounted sensor
/// further, and the rules see it as the numbers roll_deg and pitch_deg.
struct RobotAttitude {
  double roll = 0.0;   ///< \brief positive: left side up [rad]
  double pitch = 0.0;  ///< \brief positive: nose down, the sensor pitch convention [rad]
};

/// \brief What one frame gave. status Ok (even without blocks: the map and the rules still decide)
/// or Error (no cloud; the map is unchanged and no action is given).
struct DrivingFrame {
  Status status = Status::Error;  ///< \brief ok or error
  std::string error;              ///< \brief why status is error
  std::size_t points = 0;         ///< \brief points in the frame [count]
  std::string extraction;         ///< \brief "ok" or why no grid was found
  std::size_t frame_blocks = 0;   ///< \brief blocks of the frame's strongest grid [count]
  std::size_t map_blocks = 0;     ///< \brief blocks in the map after the update [count]
  RobotAttitude attitude;         ///< \brief as used for levelling [rad]
  std::optional<PlanarPose>
      odometry;      ///< \brief the robot's own motion estimate, when given [m, rad]
  MapUpdate update;  ///< \brief motion, pose, match figures
  std::vector<BlockFeature> features;  ///< \brief every detector, present or not
  std::vector<std::vector<Eigen::Vector2d>>
      trigger_centres;     ///< \brief per feature, its blocks' centres (robot frame) [m]
  RdrCase rule_case;       ///< \brief what the rules saw
  RdrInference inference;  ///< \brief action and the rules that fired
  double time_ms = 0.0;    ///< \brief extraction to action [ms]
};

/// \brief What a correction did to the rules.
struct RuleCorrection {
  std::string expected;      ///< \brief the operator's action
  bool corrected = false;    ///< \brief the rules concluded something else
  int rule_added = -1;       ///< \brief id of the new rule, -1 if none
  std::string rule_text;     ///< \brief "IF ... THEN ..."
  int attached_to = -1;      ///< \brief rule whose null branch now holds the new rule
  std::string branch;        ///< \brief "except" or "if_not"
  int checked_against = -1;  ///< \brief rule whose cornerstone the new rule was checked against
  std::string
      cornerstone_from;  ///< \brief the frame that gave that cornerstone, if this session added it
  std::string error;     ///< \brief why the rule was rejected (the rules are unchanged then)
};

/// \brief The per-frame chain of pcl_terrain_map as a library call: extract -> map -> detect ->
/// rules.
///
/// Input frames are in the sensor frame of settings.extraction.mount. The map carries over from
/// frame to frame; features are detected over the map's blocks around the robot (including the
/// ground under it), not the frame's alone.
class DrivingSession {
 public:
  /// \brief A session owning its detectors and rules; throws std::invalid_argument for impossible
  /// settings.
  DrivingSession(const DrivingSessionSettings& settings, DetectorSet detectors,
                 RippleDownRules rules);

  /// \brief Runs one frame; odometry (motion since the previous frame, in its robot frame) replaces
  /// the amount-of-motion prior for this frame's match. Never throws on bad data.
  DrivingFrame process(const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& cloud,
                       const RobotAttitude& attitude = {},
                       const std::optional<PlanarPose>& odometry = std::nullopt);

  /// \brief An operator's correct action for a processed frame: where the rules concluded
  /// otherwise, adds a rule with the given conditions (none: the first candidate of the difference
  /// list against the cornerstone of the rule that concluded). frame_name names the cornerstone in
  /// later reports. Never throws: a rejected rule comes back in RuleCorrection::error and leaves
  /// the rules unchanged.
  RuleCorrection train(const DrivingFrame& frame, const std::string& action,
                       const std::vector<RdrCondition>& conditions,
                       const std::string& frame_name = "");

  /// \brief The settings.
  const DrivingSessionSettings& settings() const { return settings_; }
  /// \brief The map so far.
  const BlockTerrainMap& map() const { return map_; }
  /// \brief The rules (grown by train()).
  const RippleDownRules& rules() const { return rules_; }
  /// \brief The detectors.
  const DetectorSet& detectors() const { return detectors_; }

 private:
  DrivingSessionSettings settings_;
  BlockTerrainMap map_;
  DetectorSet detectors_;
  RippleDownRules rules_;
  std::map<int, std::string> cornerstone_frames_;  // rule id -> frame that gave its cornerstone
};

/// \brief Quality of a map update in [0, 1]: 1 - score / max_score for a merged frame (1: the
/// placement fits exactly, 0: at the acceptance limit), 0 when the motion is unknown, 1 for the
/// first frame.
double motionQuality(const MapUpdate& update, const BlockTerrainMapSettings& settings);

}  // namespace pcl_terrain
