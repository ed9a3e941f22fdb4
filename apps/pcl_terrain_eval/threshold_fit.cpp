#include "threshold_fit.h"
#include "methods.h"

#include <pcl_terrain/hough/hough_decision.h>
#include <pcl_terrain/hough/hough_plane_classifier.h>

#include <cmath>

namespace pcl_terrain::eval {

ThresholdFit::ThresholdFit() {
  for (double t_m : {0.5, 0.6, 2.0 / 3.0, 0.75, 0.85})
    for (double t_h : {0.15, 0.25, 1.0 / 3.0, 0.4, 0.5})
      for (int t_n : {3, 5, 6, 7, 10, 15})
        for (double t_p : {0.1, 0.125, 0.2, 0.3})
          combos_.push_back({t_m, t_h, t_n, t_p});
  combos_.push_back({0.667, 0.15, 6, 0.125});  // planetary (seed 001), not on the grid exactly
}

void ThresholdFit::add(const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& cloud, const Truth& truth,
                       const std::string& preset, double resolution_deg, bool train) {
  if (!truth.valid) return;
  resolution_deg_ = resolution_deg;
  const HoughClassifierParameters params = houghParametersFor(truth, preset, resolution_deg);
  HoughPlaneClassifier<pcl::PointXYZ> classifier(params);
  classifier.setInputCloud(cloud);
  TerrainClassification first;
  if (!classifier.classify(first) || !first.space) return;  // insufficient data: excluded as in the tables
  LevelledPoints pts;
  classifier.levelPoints(pts);
  const std::size_t split = train ? 0 : 1;
  for (auto& c : combos_) {
    HoughClassifierParameters p = params;
    p.thresholds = {c.t_m, c.t_h, c.t_n, c.t_p};
    TerrainClassification r;
    decideTerrainClass(*first.space, pts.view(), p, r, pts.finite);
    ++c.n[split];
    c.cls[split] += r.terrain_class == truth.terrain_class;
    c.drive[split] += r.passable == truth.passable;
  }
}

nlohmann::json ThresholdFit::result() const {
  auto rate = [](std::size_t a, std::size_t n) { return n ? static_cast<double>(a) / static_cast<double>(n) : 0.0; };
  const Combo* best = nullptr;
  const Combo* paper = nullptr;
  for (const auto& c : combos_) {
    if (std::abs(c.t_m - 2.0 / 3.0) < 1e-9 && std::abs(c.t_h - 1.0 / 3.0) < 1e-9 && c.t_n == 7 && std::abs(c.t_p - 0.2) < 1e-9)
      paper = &c;
    if (!best || c.cls[0] > best->cls[0] || (c.cls[0] == best->cls[0] && c.drive[0] > best->drive[0])) best = &c;
  }
  auto describe = [&](const Combo& c) {
    return nlohmann::json{{"t_m", c.t_m}, {"t_h", c.t_h}, {"t_n", c.t_n}, {"t_p", c.t_p},
                          {"train_snapshots", c.n[0]}, {"test_snapshots", c.n[1]},
                          {"train_class_accuracy", rate(c.cls[0], c.n[0])}, {"test_class_accuracy", rate(c.cls[1], c.n[1])},
                          {"train_drivability", rate(c.drive[0], c.n[0])}, {"test_drivability", rate(c.drive[1], c.n[1])}};
  };
  nlohmann::json j = {{"resolution_deg", resolution_deg_}, {"combinations", combos_.size()}};
  if (best) j["fitted"] = describe(*best);
  if (paper) j["paper"] = describe(*paper);
  return j;
}

}  // namespace pcl_terrain::eval
