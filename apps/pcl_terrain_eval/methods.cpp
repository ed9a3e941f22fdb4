#include "methods.h"
#include "ransac_baseline.h"

#include <pcl_terrain/hough/hough_plane_classifier.h>

#include <Eigen/Geometry>

#include <chrono>
#include <algorithm>
#include <cmath>
#include <vector>

namespace pcl_terrain::apps {

bool HoughVariant::departs(const std::string& preset) const {
  return extensions || preset == "extended" || departures.any() || corridor.has_value();
}

HoughClassifierSettings houghParametersFor(const Truth& truth, const std::string& preset,
                                           double resolution_deg, const HoughVariant& variant) {
  HoughClassifierSettings params = HoughClassifierSettings::preset(preset);
  if (variant.extensions) params.addExtensions();
  variant.departures.applyTo(params);
  params.space.angular_resolution = deg2rad(resolution_deg);
  params.mount = truthMount(truth);
  return params;
}

CloudFrame truthFrame(const Truth& truth) {
  return truth.robot_frame ? CloudFrame::Robot : CloudFrame::Sensor;
}

Prediction runHough(const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& cloud, const Truth& truth,
                    const std::string& preset, double resolution_deg, const HoughVariant& variant) {
  Prediction p;
  try {
    HoughPlaneClassifier<pcl::PointXYZ> classifier(
        houghParametersFor(truth, preset, resolution_deg, variant));
    classifier.setInputFrame(truthFrame(truth));
    classifier.setRegionOfInterest(variant.corridor);
    classifier.setInputCloud(cloud);
    TerrainClassification result;
    classifier.classify(result);
    if (variant.corridor && variant.corridor_fallback &&
        result.status == Status::InsufficientData) {
      // The corridor is out of sight (a crest, a dip): the whole view is all there is to judge.
      classifier.setRegionOfInterest(std::nullopt);
      classifier.classify(result);
      p.whole_view = true;
    }
    p.status = result.status;
    p.terrain_class = result.terrain_class;
    p.passable = result.passable;
    p.time_ms = result.time_ms;
    p.points = result.points;
    p.error = result.error;
    const double n = result.points ? static_cast<double>(result.points) : 1.0;
    p.floor_share = static_cast<double>(result.floor_hits) / n;
    p.max_share = static_cast<double>(result.max_hits) / n;
    p.peak_bins = result.peak_bins;
    p.inclination_deg = rad2deg(result.inclination);
    p.step_m = result.step_height;
    p.off_plane_share = result.off_plane_share;
    p.by_check = result.obstacle_by_check;
  } catch (const std::exception& e) {
    p.status = Status::Error;
    p.error = e.what();
  }
  return p;
}

Prediction runRansac(const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& cloud, const Truth& truth,
                     const RansacRule& rule) {
  Prediction p;
  // Finite points in the robot frame, the floor at z = 0 (the manifest says how the sensor was
  // mounted), inside the corridor if one is given.
  const Eigen::Affine3f robot_from_input(
      truthMount(truth).robotFromInput(truthFrame(truth)).matrix().cast<float>());
  auto pts = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  const auto collect = [&](bool crop) {
    pts->clear();
    pts->reserve(cloud->size());
    for (const auto& q : *cloud)
      if (std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z)) {
        const Eigen::Vector3f r = robot_from_input * q.getVector3fMap();
        if (crop && !rule.corridor->contains(r.x(), r.y())) continue;
        pts->push_back(pcl::PointXYZ(r.x(), r.y(), r.z()));
      }
  };
  collect(rule.corridor.has_value());
  if (rule.corridor && rule.corridor_fallback && pts->size() < 100) {
    collect(false);  // the corridor is out of sight: the whole view is all there is to judge
    p.whole_view = true;
  }
  p.points = pts->size();
  if (pts->size() < 100) {
    p.status = Status::InsufficientData;
    return p;
  }
  // The plugin is loaded before the clock starts: its first load is not the baseline's time.
  const FitRansacPlaneFn fit_plane = ransacPlaneFitter(p.error);
  if (!fit_plane) {
    p.status = Status::Error;
    return p;
  }
  const auto t0 = std::chrono::steady_clock::now();
  RansacPlaneFit fit;
  fit_plane(pts, rule.distance, rule.iterations, fit);
  p.time_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  p.status = Status::Ok;
  p.terrain_class = TerrainClass::Obstacle;
  p.passable = false;
  const std::vector<float>& coeff = fit.coefficients;
  if (coeff.size() != 4) return p;  // no plane at all: obstacle
  double a = coeff[0], b = coeff[1], c = coeff[2], d = coeff[3];
  if (c < 0) {
    a = -a;
    b = -b;
    c = -c;
    d = -d;
  }
  const double share = static_cast<double>(fit.inliers) / static_cast<double>(pts->size());
  const double incline = rad2deg(std::acos(std::min(1.0, c / std::sqrt(a * a + b * b + c * c))));
  if (share < rule.min_share || incline > rule.max_plane_incline_deg) return p;
  if (incline >= rule.ramp_incline_deg) {
    p.terrain_class = TerrainClass::Ramp;
    p.passable = incline <= rule.max_incline_deg;
    return p;
  }
  const double step = -d / c;  // plane height at the robot's reference point above its floor
  if (std::abs(step) <= rule.floor_tolerance) {
    p.terrain_class = TerrainClass::Floor;
    p.passable = true;
  } else {
    p.terrain_class = step > 0 ? TerrainClass::Plateau : TerrainClass::Canyon;
    p.passable = std::abs(step) <= rule.max_step;
  }
  return p;
}

Prediction runCorridorPlane(const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& cloud,
                            const Truth& truth, const CorridorPlaneRule& rule) {
  Prediction p;
  const auto t0 = std::chrono::steady_clock::now();
  const Eigen::Affine3d robot_from_input(truthMount(truth).robotFromInput(truthFrame(truth)));
  std::vector<Eigen::Vector3d> pts;
  for (const auto& q : *cloud) {
    if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z)) continue;
    const Eigen::Vector3d r = robot_from_input * q.getVector3fMap().cast<double>();
    if (rule.corridor.contains(r.x(), r.y())) pts.push_back(r);
  }
  p.points = pts.size();
  if (pts.size() < std::max<std::size_t>(rule.min_points, 3)) {
    p.status = Status::InsufficientData;
    p.error = "insufficient data: " + std::to_string(pts.size()) + " points in the corridor";
    return p;
  }
  // z = a x + b y + c about the centroid: the normal equations of the centred coordinates.
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& q : pts) mean += q;
  mean /= static_cast<double>(pts.size());
  Eigen::Matrix2d m = Eigen::Matrix2d::Zero();
  Eigen::Vector2d v = Eigen::Vector2d::Zero();
  for (const auto& q : pts) {
    const Eigen::Vector3d d = q - mean;
    m += d.head<2>() * d.head<2>().transpose();
    v += d.head<2>() * d.z();
  }
  p.status = Status::Ok;
  p.terrain_class = TerrainClass::Obstacle;
  p.passable = false;
  if (std::abs(m.determinant()) < 1e-12) return p;  // the points lie on a line: no plane
  const Eigen::Vector2d ab = m.ldlt().solve(v);
  double worst = 0.0;
  for (const auto& q : pts) {
    const Eigen::Vector3d d = q - mean;
    worst = std::max(worst, std::abs(d.z() - ab.dot(d.head<2>())));
  }
  p.inclination_deg = rad2deg(std::atan(ab.norm()));
  p.step_m = worst;
  p.time_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  if (worst > rule.max_step) return p;
  if (p.inclination_deg >= rule.ramp_incline_deg) {
    p.terrain_class = TerrainClass::Ramp;
    p.passable = p.inclination_deg <= rule.max_incline_deg;
  } else {
    p.terrain_class = TerrainClass::Floor;
    p.passable = true;
  }
  return p;
}

}  // namespace pcl_terrain::apps
