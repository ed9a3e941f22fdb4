#include "threshold_fit.h"
#include "methods.h"

#include <pcl_terrain/hough/hough_decision.h>
#include <pcl_terrain/hough/hough_plane_classifier.h>

#include <cmath>

namespace pcl_terrain::apps {

namespace {
// Obstacle-check shares searched (index k + 1 in Combo::by_share); the extended preset uses 0.2.
constexpr std::array<double, 8> kShares = {0.05, 0.1, 0.15, 0.2, 0.25, 0.3, 0.4, 0.5};
// by_share index of the extended preset's share (the row "extended" of the result).
std::size_t extendedShareIndex() {
  const double share = HoughClassifierSettings::preset("extended").obstacle_check.max_share;
  for (std::size_t k = 0; k < kShares.size(); ++k)
    if (std::abs(kShares[k] - share) < 1e-9) return k + 1;
  return 0;  // not on the grid: the row shows the check off
}
}  // namespace

ThresholdFit::ThresholdFit() {
  const std::vector<Score> scores(kShares.size() + 1);
  for (double t_m : {0.5, 0.6, 2.0 / 3.0, 0.75, 0.85})
    for (double t_h : {0.15, 0.25, 1.0 / 3.0, 0.4, 0.5})
      for (int t_n : {3, 5, 6, 7, 10, 15})
        for (double t_p : {0.1, 0.125, 0.2, 0.3}) combos_.push_back({t_m, t_h, t_n, t_p, scores});
  combos_.push_back(
      {0.667, 0.15, 6, 0.125, scores});  // planetary (seed 001), not on the grid exactly
}

void ThresholdFit::add(const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& cloud, const Truth& truth,
                       const std::string& preset, double resolution_deg,
                       const HoughVariant& variant, bool train) {
  if (!truth.valid) return;
  resolution_deg_ = resolution_deg;
  extensions_ = variant.departs(preset);
  HoughClassifierSettings params = houghParametersFor(truth, preset, resolution_deg, variant);
  // The check runs on every non-obstacle verdict but never fires (share > 1 is impossible): its
  // share is kept and each candidate share is applied below.
  params.obstacle_check.enabled = true;
  params.obstacle_check.max_share = 1.0;
  HoughPlaneClassifier<pcl::PointXYZ> classifier(params);
  classifier.setInputFrame(truthFrame(truth));
  classifier.setRegionOfInterest(variant.corridor);
  classifier.setInputCloud(cloud);
  TerrainClassification first;
  if (!classifier.classify(first) || !first.space)
    return;  // insufficient data: excluded as in the tables
  LevelledPoints pts;
  classifier.levelPoints(pts);
  const std::size_t split = train ? 0 : 1;
  for (auto& c : combos_) {
    HoughClassifierSettings p = params;
    p.thresholds = {c.t_m, c.t_h, c.t_n, c.t_p};
    TerrainClassification decided;
    decideTerrainClass(*first.space, pts.view(), p, decided, pts.finite);
    for (std::size_t k = 0; k < c.by_share.size(); ++k) {
      TerrainClassification r = decided;
      if (k > 0) applyObstacleCheck(r, kShares[k - 1]);
      Score& s = c.by_share[k];
      ++s.n[split];
      s.cls[split] += r.terrain_class == truth.terrain_class;
      s.drive[split] += r.passable == truth.passable;
    }
  }
}

nlohmann::json ThresholdFit::result() const {
  auto rate = [](std::size_t a, std::size_t n) {
    return n ? static_cast<double>(a) / static_cast<double>(n) : 0.0;
  };
  const Combo* best = nullptr;
  std::size_t best_k = 0;
  const Combo* paper = nullptr;
  for (const auto& c : combos_) {
    if (std::abs(c.t_m - 2.0 / 3.0) < 1e-9 && std::abs(c.t_h - 1.0 / 3.0) < 1e-9 && c.t_n == 7 &&
        std::abs(c.t_p - 0.2) < 1e-9)
      paper = &c;
    for (std::size_t k = 0; k < c.by_share.size(); ++k) {
      const Score& s = c.by_share[k];
      const Score* b = best ? &best->by_share[best_k] : nullptr;
      if (!b || s.cls[0] > b->cls[0] || (s.cls[0] == b->cls[0] && s.drive[0] > b->drive[0])) {
        best = &c;
        best_k = k;
      }
    }
  }
  auto describe = [&](const Combo& c, std::size_t k) {
    const Score& s = c.by_share[k];
    return nlohmann::json{{"t_m", c.t_m},
                          {"t_h", c.t_h},
                          {"t_n", c.t_n},
                          {"t_p", c.t_p},
                          {"obstacle_share", k ? nlohmann::json(kShares[k - 1]) : nlohmann::json()},
                          {"train_snapshots", s.n[0]},
                          {"test_snapshots", s.n[1]},
                          {"train_class_accuracy", rate(s.cls[0], s.n[0])},
                          {"test_class_accuracy", rate(s.cls[1], s.n[1])},
                          {"train_drivability", rate(s.drive[0], s.n[0])},
                          {"test_drivability", rate(s.drive[1], s.n[1])}};
  };
  nlohmann::json j = {{"resolution_deg", resolution_deg_},
                      {"extensions", extensions_},
                      {"combinations", combos_.size() * (kShares.size() + 1)}};
  if (best) j["fitted"] = describe(*best, best_k);
  if (paper) {
    j["paper"] = describe(*paper, 0);
    if (extensions_) j["extended"] = describe(*paper, extendedShareIndex());
  }
  return j;
}

}  // namespace pcl_terrain::apps
