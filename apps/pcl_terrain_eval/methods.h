#pragma once
// The methods compared on each snapshot: the Hough classifier (seed 000) and a RANSAC-plane
// baseline.
#include "manifest.h"

#include <pcl_terrain/common/robot_region.h>
#include <pcl_terrain/options/classifier_options.h>
#include <pcl_terrain/hough/decision_thresholds.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <optional>
#include <string>

namespace pcl_terrain::apps {

/// Departures from the seed to evaluate on top of a preset: all of the "extended" preset's if
/// extensions, then any single setting given (unset: the preset's value).
struct HoughVariant {
  bool extensions = false;
  options::DepartureOptions departures;  // single departures set on the command line
  /// \brief --corridor: only points in this robot-frame rectangle vote (unset: all) [m]
  ///
  /// Not in the seed: the ground the rover will drive over, as the DEM truth (docs/DEM.md).
  std::optional<RobotRegion> corridor;
  /// \brief --corridor-fallback: judge the whole view if the corridor has < min_points [flag]
  bool corridor_fallback = false;
  /// Whether any departure is in force for this preset.
  bool departs(const std::string& preset) const;
};

/// The classifier settings for one snapshot: the preset ("paper", "planetary", "extended"), the
/// angular resolution [deg], the variant's departures and the snapshot's sensor mount (no attitude
/// when the cloud is already in the levelled robot frame).
HoughClassifierSettings houghParametersFor(const Truth& truth, const std::string& preset,
                                           double resolution_deg, const HoughVariant& variant);

/// The frame the snapshot's points are in (the manifest's "frame").
CloudFrame truthFrame(const Truth& truth);

/// HoughPlaneClassifier with houghParametersFor's settings on one snapshot.
Prediction runHough(const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& cloud, const Truth& truth,
                    const std::string& preset, double resolution_deg, const HoughVariant& variant);

/// Thresholds of the RANSAC baseline: what a PCL user would write instead.
struct RansacRule {
  double distance = 0.05;  // inlier band [m]
  int iterations = 1000;   // RANSAC iterations
  double min_share = 0.5;  // the largest plane must hold this share of the points, else obstacle
  double ramp_incline_deg = 5;        // steeper: ramp
  double floor_tolerance = 0.05;      // |plane height - ground| for floor [m]
  double max_step = 0.2;              // passable plateau/canyon [m]
  double max_incline_deg = 35;        // passable ramp [deg]
  double max_plane_incline_deg = 45;  // a steeper largest plane is a wall: obstacle
  /// \brief only points inside this rectangle of the robot frame are fitted (unset: all) [m]
  std::optional<RobotRegion> corridor;
  /// \brief too few points (< 100) in the corridor: fit the whole view instead [flag]
  bool corridor_fallback = false;
};

/// pcl::SACSegmentation plane: the largest plane's inlier share, incline and height decide.
Prediction runRansac(const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& cloud, const Truth& truth,
                     const RansacRule& rule);

/// \brief The corridor plane check's settings: the robot's limits on the corridor's points.
///
/// Not in any seed (--corridor, docs/DEM.md).
struct CorridorPlaneRule {
  /// \brief the points judged, a rectangle of the robot frame [m]
  RobotRegion corridor{1.0, 3.0, -0.3, 0.3};
  std::size_t min_points = 30;  ///< \brief fewer points in the corridor: insufficient data [count]
  double max_step = 0.2;        ///< \brief a point farther from the plane: obstacle [m]
  double max_incline_deg = 35;  ///< \brief a steeper plane is an impassable ramp [deg]
  double ramp_incline_deg = 5;  ///< \brief a plane this steep or steeper is a ramp [deg]
};

/// \brief The corridor plane check: floor, ramp or obstacle from one plane of the corridor's
/// points.
///
/// The least-squares plane z = a x + b y + c of the finite points inside rule.corridor (robot
/// frame); obstacle if a point lies more than max_step above or below it, else ramp (incline >=
/// ramp_incline_deg, passable up to max_incline_deg) or floor. inclination_deg [deg] and step_m
/// [m] of the prediction are the plane's incline and the largest residual.
Prediction runCorridorPlane(const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& cloud,
                            const Truth& truth, const CorridorPlaneRule& rule);

}  // namespace pcl_terrain::apps
