#pragma once
/// \file ground_segmentation_settings.h
/// \brief Every setting of HoughGroundSegmentation, with its default, in one place
/// (docs/GROUND.md).

#include <pcl_terrain/common/enum_names.h>
#include <pcl_terrain/common/sensor_mount.h>
#include <pcl_terrain/hough/decision_thresholds.h>
#include <pcl_terrain/hough/vote_kernel.h>

#include <string>

namespace pcl_terrain {

/// \brief The polar cells around the sensor: rings whose width grows with range, each cut into
/// sectors of about the ring's width, so that every cell of a LiDAR scan holds a similar number of
/// points (the density falls with range) and far cells are still planes.
struct GroundZoneSettings {
  /// \brief points horizontally nearer to the sensor never vote (vehicle body, no-returns) [m]
  double min_range = 1.0;
  double max_range = 80.0;  ///< \brief points farther never vote and are non-ground [m]
  double cell_size = 2.0;   ///< \brief radial and tangential size of the cells near the sensor [m]
  /// \brief cells widen to growth x range when that is larger than cell_size [fraction]
  double growth = 0.1;
  int min_sectors = 8;    ///< \brief fewest sectors of a ring [count]
  int max_sectors = 256;  ///< \brief most sectors of a ring [count]
  /// \brief Survey clouds: per scan, max_range grows to the farthest point and cell_size follows
  /// the density (cells of about points_per_cell points); the two values above are then only the
  /// start.
  bool fit_to_cloud = false;
  double points_per_cell = 40.0;  ///< \brief with fit_to_cloud [count]
  /// \brief Throws std::invalid_argument naming the field.
  void validate() const;
};

/// \brief The Hough space every cell votes in: angles and heights relative to the ground the cell's
/// inner neighbours predict, so one normal table serves all cells.
struct GroundCellVoteSettings {
  /// \brief largest change of slope from the predicted ground, both axes [rad]
  double angle_range = deg2rad(9.0);
  double angle_step = deg2rad(4.5);  ///< \brief sample step of that window [rad]
  double below = 1.2;     ///< \brief the window reaches this far below the predicted ground [m]
  double bin_size = 0.1;  ///< \brief height bin [m]; the window holds 24 bins
  /// \brief voting implementation (all give the same counts)
  VoteKernel kernel = VoteKernel::Auto;
  /// \brief Throws std::invalid_argument naming the field.
  void validate() const;
};

/// \brief How the ground near the vehicle (the seed of every ring) is found.
struct GroundSeedSettings {
  double range = 15.0;  ///< \brief points within this horizontal range vote for the seed plane [m]
  /// \brief largest tilt of that plane from the mount's level [rad]
  double angle_range = deg2rad(15.0);
  double angle_step = deg2rad(2.5);  ///< \brief angle sample step [rad]
  double height_window = 1.6;  ///< \brief searched +-this around the expected ground height [m]
  /// \brief level the scan by the seed plane (the attitude is then not needed)
  bool estimate_attitude = true;
  /// \brief ... when it is tilted by more than this from the mount's level: a crowned road between
  /// curbs tilts a plane fit by a fraction of a degree, which the cells follow anyway [rad]
  double min_tilt = deg2rad(1.0);
  /// \brief take the sensor height from the scan, not from the mount
  bool estimate_height = false;
  double max_height = 100.0;  ///< \brief estimate_height: largest height searched [m]
  /// \brief Throws std::invalid_argument naming the field.
  void validate() const;
};

/// \brief What makes a cell's surface ground, and what makes a cell passable.
struct GroundDecisionSettings {
  std::size_t min_points = 5;   ///< \brief cells with fewer points are unknown [count]
  std::size_t min_support = 4;  ///< \brief fewest points of a surface in a cell [count]
  /// \brief a lower surface needs this share of the best surface's points [fraction]
  double support_share = 0.2;
  double above = 0.5;  ///< \brief ground may rise this far above its prediction within a cell [m]
  /// \brief ... and this far at the boundary with the cell it is predicted from [m]
  double max_rise = 0.3;
  /// \brief When this share of a cell's points lies below its vote window and they form a surface,
  /// the prediction drops to it (a prediction carried onto a roof); 0 turns this off [fraction]
  double reanchor_share = 0.1;
  /// \brief rms distance of a ground surface's points from its plane (vegetation is rougher) [m]
  double max_roughness = 0.05;
  /// \brief points up to this far above the cell's ground plane are ground [m]
  double band_above = 0.15;
  double band_below = 0.5;  ///< \brief points up to this far below it are ground [m]
  /// \brief the plane is refitted to the points within this distance of the first fit [m]
  double fit_band = 0.1;
  /// \brief a larger height change to a neighbour makes the cell a step [m]
  double step_min = 0.1;
  /// \brief ground higher than all its ground neighbours by more is no ground (roofs) [m]
  double max_jump = 0.5;
  /// \brief The same for groups of cells: cells whose ground continues across their boundaries
  /// within this step form one surface, and a surface that steps down by more to every observed
  /// cell around it is no ground (a roof larger than a cell, a bridge deck), unless it reaches
  /// the ring nearest the sensor [m]; 0 turns the test off.
  double island_step = 0.5;
  double ramp_min_incline = deg2rad(5.0);  ///< \brief a steeper cell is a ramp [rad]
  /// \brief points this far above the ground (and below clearance) block the cell [m]
  double obstacle_height = 0.25;
  /// \brief points higher above the ground (branches, signs) do not block [m]
  double clearance = 2.0;
  /// \brief this many blocking points make the cell an obstacle [count]
  std::size_t obstacle_points = 3;
  /// \brief A point within the band is not ground if the points of its column (a column_size
  /// square) up to column_height above the ground span column_extent or more: the foot of a wall, a
  /// trunk or a bush stands up, the ground is a thin layer.
  double column_height = 0.5;  ///< \brief [m]; 0 turns the column test off
  double column_size = 0.15;   ///< \brief side of a column [m]
  double column_extent = 0.2;  ///< \brief [m]
  /// \brief points this close to the lowest of a standing column stay ground [m]
  double column_layer = 0.03;
  /// \brief The points standing above a cell's ground that fit one vertical plane within wall_rms
  /// are a wall; points of the band within wall_band of it are its foot, not ground.
  double wall_rms = 0.1;     ///< \brief [m]; 0 turns the wall test off
  double wall_band = 0.1;    ///< \brief [m]
  PassabilityLimits limits;  ///< \brief largest passable step [m] and incline [rad]
  /// \brief Throws std::invalid_argument naming the field.
  void validate() const;
};

/// \brief A last step for terrain that no cell plane follows (hillsides that bend within a cell,
/// breaks of slope): a grid of ground heights (the median height of the ground points in each
/// square, empty squares filled from their neighbours) is interpolated at every point, and the
/// points from `below` under it to `above` over it are ground; repeated `passes` times, each from
/// the labels of the one before. Off (0 passes) for LiDAR scans, where vegetation and building feet
/// lie as close to the ground as grass does; on in the "survey" preset (docs/GROUND.md).
struct GroundSurfaceSettings {
  int passes = 0;  ///< \brief times the surface is rebuilt and the points relabelled [count]
  double cell_size = 5.0;  ///< \brief side of a square of the height grid [m]
  double above = 0.8;      ///< \brief highest ground over the surface [m]
  double below = 3.0;      ///< \brief deepest ground under it (infinity: every point under it) [m]
  /// \brief Throws std::invalid_argument naming the field.
  void validate() const;
};

/// \brief A last step for survey clouds after Pingel et al. (2013)'s simple morphological filter
/// (SMRF): a grid of the lowest point per square, empty squares filled, is opened with square
/// windows of growing radius; squares an opening lowers by more than `slope` x its radius stand on
/// something (roofs, canopies, shrubs). The surface of the other squares, filled again, is
/// interpolated at every point, and a point is ground when it lies at most `threshold` plus
/// `scalar` x the surface's local slope above it (`ground_threshold` for the points steps (1)-(6)
/// already call ground): it takes the low vegetation and low roofs the cells' 2 m band keeps, and
/// gives back the steep broken terrain whose cells are refused. Off (max_window 0) for LiDAR scans
/// and indoors; on in the "survey" preset (docs/GROUND.md).
struct GroundMorphologySettings {
  /// \brief largest radius of the opening window (half its side) [m]; 0 turns the step off
  double max_window = 0.0;
  double cell_size = 1.0;  ///< \brief side of a square of the minimum-height grid [m]
  /// \brief the radius grows by this each opening (at least one square) [m]
  double window_step = 1.0;
  /// \brief an opening of radius r lowering a square by over slope x r makes it an object [m/m]
  double slope = 0.15;
  /// \brief highest ground over the provisional surface for points the cells call non-ground [m]
  double threshold = 0.5;
  /// \brief ... for points the cells call ground [m]
  double ground_threshold = 0.5;
  /// \brief both thresholds grow by this times the surface's slope at the point [m per m/m]
  double scalar = 1.25;
  /// \brief deepest ground under the surface (infinity: every point under it) [m]
  double below = 0.5;
  /// \brief Throws std::invalid_argument naming the field.
  void validate() const;
};

/// \brief The kinds of data the segmentation has settings for: Lidar (the defaults: a spinning
/// LiDAR on a vehicle), Survey (georeferenced airborne or mapping clouds: levelled, no vehicle, the
/// ground height unknown, uniform cells), Indoor (room scans and RGB-D frames: small cells, short
/// range, the height unknown).
enum class GroundPreset { Lidar, Survey, Indoor };

/// \brief The preset names of pcl_terrain_ground --preset and the Python keywords.
constexpr auto enumNameTable(GroundPreset) {
  return makeEnumNames<GroundPreset>("ground preset", "?", {"lidar", "survey", "indoor"});
}

/// \brief Every setting of HoughGroundSegmentation.
struct GroundSegmentationSettings {
  SensorMount mount;  ///< \brief where the sensor sits (height [m], pitch, roll [rad])
  CloudFrame input_frame = CloudFrame::Sensor;  ///< \brief frame of the input clouds
  GroundZoneSettings zones;                     ///< \brief the polar cells
  GroundCellVoteSettings vote;                  ///< \brief the per-cell Hough space
  GroundSeedSettings seed;                      ///< \brief the ground near the vehicle
  GroundDecisionSettings decision;              ///< \brief ground, classes and passability
  GroundSurfaceSettings surface;                ///< \brief the relabelling by a height grid
  /// \brief the morphological relabelling after it (survey clouds)
  GroundMorphologySettings morphology;
  bool use_priors = false;  ///< \brief carry cell planes over to the next scan (a sequence)
  /// \brief Throws std::invalid_argument naming the first impossible field.
  void validate() const;

  /// \brief The settings for a kind of data (GroundPreset).
  static GroundSegmentationSettings preset(GroundPreset preset);
  /// \brief The settings for a preset by name ("lidar", "survey", "indoor"); throws
  /// std::invalid_argument "unknown ground preset 'NAME' (lidar, survey, indoor)" otherwise.
  static GroundSegmentationSettings preset(const std::string& name);
};

}  // namespace pcl_terrain
