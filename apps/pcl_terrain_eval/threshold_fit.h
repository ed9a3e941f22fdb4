#pragma once
// --fit: the seed's future work. Searches t_m, t_h, t_n, t_p and the obstacle check's share on a
// training split and reports the test-split accuracy next to the paper's constants. Streams: one
// vote per snapshot, then Algorithm 3 re-decided on the same accumulator for every threshold
// combination (and the check's verdict for every share), so nothing is kept in memory.
#include "manifest.h"
#include "methods.h"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <nlohmann/json.hpp>

#include <array>
#include <string>
#include <vector>

namespace pcl_terrain::apps {

class ThresholdFit {
 public:
  /// Grid of candidate thresholds; the paper's (2/3, 1/3, 7, 1/5) and planetary sets are always
  /// included, each without the obstacle check and with it at several shares.
  ThresholdFit();
  /// Votes the snapshot at resolution_deg and scores every combination; train decides the split.
  /// variant: the run's departures from the seed (the obstacle check's share is searched here).
  void add(const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& cloud, const Truth& truth,
           const std::string& preset, double resolution_deg, const HoughVariant& variant,
           bool train);
  /// Best combination on train (by five-class accuracy, ties by drivability), with test accuracies,
  /// the paper's constants without the check and (if the run had extensions) with the default
  /// check.
  nlohmann::json result() const;

 private:
  struct Score {
    std::array<std::size_t, 2> n{}, cls{}, drive{};  // [train, test]
  };
  struct Combo {
    double t_m, t_h;
    int t_n;
    double t_p;
    std::vector<Score> by_share;  // [0]: no obstacle check; [k]: check with kShares[k - 1]
  };
  std::vector<Combo> combos_;
  double resolution_deg_ = 0;
  bool extensions_ = false;
};

}  // namespace pcl_terrain::apps
