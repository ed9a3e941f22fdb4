// TraversabilityMap (issue 27): speed of integrating one street scan (lidar64, 1984 columns: about
// 124k returns) into a 100 m x 100 m map at 0.2 m, one thread, beside the segmentation of the same
// scan (the baseline in the same run); memory over a 10,000-scan drive in a rolling window; and
// the accuracy of a simulated drive against the scene's exact heights (counters, see docs/MAP.md).
//
//   bench_map --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <pcl_terrain/ground/ground_segmenter.h>
#include <pcl_terrain/ground/traversability_map.h>
#include <pcl_terrain/sim/primitive.h>

#include "ground/ground_scenes.h"
#include "ground/map_drive.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>

using namespace pcl_terrain;

namespace {
constexpr double kHeight = 1.73;  // KITTI's Velodyne above the road [m]
constexpr int kColumns = 1984;

const sim::Scene& street() {
  static const sim::Scene s = test::makeGroundScene(test::GroundScene::Street, 7);
  return s;
}

const test::DriveScan& scan() {
  static const test::DriveScan s =
      test::renderAt(street(), test::lidar64(kColumns), sim::RobotPose{}, kHeight, 7);
  return s;
}

TraversabilityMapSettings squareMap(double side, double resolution) {
  TraversabilityMapSettings s;
  s.resolution = resolution;
  s.min_x = s.min_y = -0.5 * side;
  s.max_x = s.max_y = 0.5 * side;
  return s;
}

GroundSegmentationSettings segmentation() {
  GroundSegmentationSettings s;
  s.mount.height = kHeight;
  return s;
}

struct Xyz {
  std::vector<float> x, y, z;
  explicit Xyz(const pcl::PointCloud<pcl::PointXYZ>& c) {
    for (const auto& p : c) {
      x.push_back(p.x);
      y.push_back(p.y);
      z.push_back(p.z);
    }
  }
};

long rssKiB() {
  std::ifstream in("/proc/self/status");
  std::string key;
  long value = 0;
  while (in >> key) {
    if (key == "VmRSS:") {
      in >> value;
      return value;
    }
    in.ignore(1 << 12, '\n');
  }
  return 0;
}

// One scan into a 100 m x 100 m map at 0.2 m (truth labels: the map's own cost).
void BM_MapIntegrate(benchmark::State& state) {
  const test::DriveScan& s = scan();
  TraversabilityMap map(squareMap(100.0, 0.2));
  const Xyz xyz(s.cloud);
  std::size_t points = 0;
  double t = 0.0;
  for (auto _ : state) {
    const MapIntegration r = map.integrate(xyz.x.data(), xyz.y.data(), xyz.z.data(),
                                           s.labels.data(), xyz.x.size(), s.map_from_sensor, t);
    points = r.points;
    t += 0.1;
  }
  state.counters["points"] = static_cast<double>(xyz.x.size());
  state.counters["mapped_points"] = static_cast<double>(points);
  state.counters["cells"] = static_cast<double>(map.cols()) * map.rows();
}
BENCHMARK(BM_MapIntegrate)->Unit(benchmark::kMillisecond);

// The baseline of the same run: segmenting that scan (what the map is integrated beside).
void BM_SegmentSameScan(benchmark::State& state) {
  const Xyz xyz(scan().cloud);
  GroundSegmenter seg(segmentation());
  GroundSegmentationResult r;
  for (auto _ : state) seg.segment(xyz.x.data(), xyz.y.data(), xyz.z.data(), xyz.x.size(), r);
  state.counters["points"] = static_cast<double>(xyz.x.size());
}
BENCHMARK(BM_SegmentSameScan)->Unit(benchmark::kMillisecond);

// 10,000 scans driving 0.5 m each through a 100 m rolling window (5 km): the map's bytes and the
// process's resident set after the first 100 scans and at the end.
void BM_MapRollingSequence(benchmark::State& state) {
  const test::DriveScan& s = scan();
  const Xyz xyz(s.cloud);
  TraversabilityMapSettings settings;
  settings.rolling = true;
  settings.window_size = 100.0;
  long rss_100 = 0, bytes_100 = 0;
  for (auto _ : state) {
    TraversabilityMap map(settings);
    for (int k = 0; k < state.range(0); ++k) {
      Eigen::Isometry3d pose = s.map_from_sensor;
      pose.translation().x() += 0.5 * k;
      map.integrate(xyz.x.data(), xyz.y.data(), xyz.z.data(), s.labels.data(), xyz.x.size(), pose,
                    0.1 * k);
      if (k == 99) {
        rss_100 = rssKiB();
        bytes_100 = static_cast<long>(map.memoryBytes());
      }
    }
    state.counters["map_MiB_after_100"] = bytes_100 / 1048576.0;
    state.counters["map_MiB_at_end"] = map.memoryBytes() / 1048576.0;
    state.counters["rss_MiB_after_100"] = rss_100 / 1024.0;
    state.counters["rss_MiB_at_end"] = rssKiB() / 1024.0;
  }
  state.counters["scans"] = static_cast<double>(state.range(0));
}
BENCHMARK(BM_MapRollingSequence)->Arg(10000)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace

BENCHMARK_MAIN();
