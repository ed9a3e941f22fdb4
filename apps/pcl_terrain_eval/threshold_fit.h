#pragma once
// --fit: the seed's future work. Searches t_m, t_h, t_n, t_p on a training split and reports the
// test-split accuracy next to the paper's constants. Streams: one vote per snapshot, then Algorithm 3
// re-decided on the same accumulator for every threshold combination, so nothing is kept in memory.
#include "manifest.h"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <nlohmann/json.hpp>

#include <array>
#include <string>
#include <vector>

namespace pcl_terrain::eval {

class ThresholdFit {
 public:
  /// Grid of candidate thresholds; the paper's (2/3, 1/3, 7, 1/5) and planetary sets are always included.
  ThresholdFit();
  /// Votes the snapshot at resolution_deg and scores every combination; train decides the split.
  void add(const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& cloud, const Truth& truth, const std::string& preset,
           double resolution_deg, bool train);
  /// Best combination on train (by five-class accuracy, ties by drivability), with test accuracies,
  /// and the paper's constants on the same test split.
  nlohmann::json result() const;

 private:
  struct Combo {
    double t_m, t_h;
    int t_n;
    double t_p;
    std::array<std::size_t, 2> n{}, cls{}, drive{};  // [train, test]
  };
  std::vector<Combo> combos_;
  double resolution_deg_ = 0;
};

}  // namespace pcl_terrain::eval
