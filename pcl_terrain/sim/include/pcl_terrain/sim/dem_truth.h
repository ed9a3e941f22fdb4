#pragma once
/// \file dem_truth.h
/// \brief Ground truth from a DEM alone: where a rover may stand, and what lies in the corridor
/// it would drive next (docs/DEM.md, "The truth rule", states the rule these functions implement).

#include <pcl_terrain/common/enum_names.h>
#include <pcl_terrain/common/terrain_class.h>
#include <pcl_terrain/sim/height_field.h>
#include <pcl_terrain/sim/label.h>
#include <pcl_terrain/sim/scene.h>
#include <pcl_terrain/sim/scene_label.h>

#include <cmath>
#include <string>

namespace pcl_terrain::sim {

/// \brief The planetary robot and the corridor its truth is taken over. Frames: the robot frame of
/// sensor_mount.h (levelled, x along the heading, z = 0 on the robot's ground).
struct DemRobot {
  RobotLimits limits;             ///< \brief largest step 0.2 m, incline 35 deg (seed 000, 2.3.1)
  double footprint_length = 0.8;  ///< \brief body length, centred on the reference point [m]
  double footprint_width = 0.6;   ///< \brief body width; also the corridor's width [m]
  /// \brief corridor start ahead of the reference point [m]: where the seed's mount (0.45 m, 2 deg
  /// down, 39 deg vfov) first sees ground
  double ahead_near = 1.0;
  double ahead_far = 3.0;                      ///< \brief corridor end [m]: the next 2 m of travel
  double ramp_min_incline = 5.0 * M_PI / 180;  ///< \brief flatter corridors are floor [rad]
  /// \brief Throws std::invalid_argument naming the first impossible value.
  void validate() const;
};

/// \brief What the corridor is (the per-kind rows of the evaluation).
enum class DemKind { Floor, Ramp, Step, Obstacle };

/// \brief Lower-case kind names of manifests ("floor", "ramp", "step", "obstacle").
constexpr auto enumNameTable(DemKind) {
  return makeEnumNames<DemKind>("DEM terrain kind", "obstacle",
                                {"floor", "ramp", "step", "obstacle"});
}

/// \brief The truth of one pose, with the measures it was decided by.
struct DemTruth {
  bool valid = false;  ///< \brief the corridor lies wholly on data with >= 3 nodes across
  DemKind kind = DemKind::Obstacle;                     ///< \brief floor / ramp / step / obstacle
  TerrainClass terrain_class = TerrainClass::Obstacle;  ///< \brief the five-class name of it
  bool passable = false;                                ///< \brief drivable for the robot
  double incline = 0.0;         ///< \brief incline of the corridor's least-squares plane [rad]
  double max_jump = 0.0;        ///< \brief largest height difference of 4-neighbour nodes [m]
  double max_residual = 0.0;    ///< \brief largest |height - plane| [m]
  double steep_share = 0.0;     ///< \brief cells steeper than the incline limit [fraction]
  double split_residual = 0.0;  ///< \brief two-plane fit of a step: largest residual [m]
  double split_at = 0.0;        ///< \brief ... and where it splits, robot-frame x [m]
  std::size_t nodes = 0;        ///< \brief DEM nodes in the corridor [count]
  std::string reason;           ///< \brief why it is not valid
};

/// \brief A rover standing on the DEM.
struct DemPlacement {
  bool valid = false;  ///< \brief the footprint lies on data and is no steeper than the limit
  RobotPose pose;      ///< \brief x, y, yaw as asked; z the footprint plane at (x, y) [m]
  double pitch = 0.0;  ///< \brief body pitch from the footprint plane, REP-103 (+ nose down) [rad]
  double roll = 0.0;   ///< \brief body roll from the footprint plane, as SensorMount's roll [rad]
  std::string reason;  ///< \brief why it is not valid
};

/// \brief Puts the robot at (x, y) [m] heading yaw [rad]: the least-squares plane of the DEM nodes
/// under its footprint gives its height and attitude. Not valid on nodata, off the grid, or where
/// that plane is steeper than limits.max_incline (it could not have driven there).
DemPlacement placeRobot(const HeightField& field, double x, double y, double yaw,
                        const DemRobot& robot);

/// \brief The truth of the corridor ahead of `pose` (docs/DEM.md): step if a 4-neighbour jump >
/// max_step splits it into two planes across the heading (each within max_step / 2, their heights
/// at the split more than max_step apart), obstacle if a jump or a residual > max_step otherwise,
/// else ramp (incline >= ramp_min_incline, passable <= max_incline) or floor.
DemTruth demTruth(const HeightField& field, const RobotPose& pose, const DemRobot& robot);

/// \brief The label kind of one surface point: rock (step or relief beyond the robot), crater rim
/// (steeper than the limit), ramp (>= 5 deg), regolith; drivable for the first two false.
SurfaceKind classifySurface(const SurfaceAt& surface, const RobotLimits& limits, bool& drivable);

}  // namespace pcl_terrain::sim
