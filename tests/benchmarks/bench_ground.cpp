// Whole-scan ground segmentation speed (issue 12), one thread, with PCL's baselines measured in the
// same run on the same scan: pcl::ProgressiveMorphologicalFilter (the PCL tutorial's settings) and
// a RANSAC plane (pcl::SACSegmentation, 0.2 m). The scan is a KITTI-like street from the
// simulator's lidar64 (64 beams, 1984 columns: about 124k returns). Also: memory over 1,000 scans
// (allocations per scan after the first), and the Hough classifier on the same scan (the
// pcl_terrain_classify time_ms comparison).
//
//   bench_ground --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <pcl_terrain/ground/hough_ground_segmentation.h>
#include <pcl_terrain/hough/hough_plane_classifier.h>

#include "ground/ground_scenes.h"

#include <benchmark/benchmark.h>
#include <pcl/ModelCoefficients.h>
#include <pcl/PointIndices.h>
#include <pcl/io/pcd_io.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/segmentation/progressive_morphological_filter.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <atomic>
#include <cstdlib>
#include <fstream>
#include <new>
#include <string>

// Every allocation of the process is counted, so that a benchmark can say how many a scan costs.
namespace {
std::atomic<std::size_t> g_allocations{0};
}
void* operator new(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}

using namespace pcl_terrain;

namespace {
constexpr double kHeight = 1.73;  // KITTI's Velodyne above the road [m]
constexpr int kColumns = 1984;    // azimuth steps: about 124k returns on the street

/// \brief The benchmark scan: finite points only, in the sensor frame (level sensor).
const pcl::PointCloud<pcl::PointXYZ>::Ptr& scan() {
  static const pcl::PointCloud<pcl::PointXYZ>::Ptr cloud = [] {
    const test::LabelledScan s =
        test::renderScan(test::makeGroundScene(test::GroundScene::Street, 7),
                         test::lidar64(kColumns), kHeight, 0.0, 0.0, 7);
    auto c = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    for (const auto& p : *s.cloud)
      if (std::isfinite(p.x)) c->push_back(p);
    // The same scan for the tools' time_ms comparison (docs/GROUND.md), if asked for.
    if (const char* path = std::getenv("BENCH_GROUND_WRITE_SCAN"))
      pcl::io::savePCDFileBinary(path, *c);
    return c;
  }();
  return cloud;
}

GroundSegmentationSettings settings() {
  GroundSegmentationSettings s;
  s.mount.height = kHeight;
  s.zones.min_range = 2.7;
  return s;
}

/// \brief Times extract(ground) once per iteration; counts the scan's points and the ground found.
template <typename Extract>
void timeGroundExtraction(benchmark::State& state, Extract extract) {
  pcl::Indices ground;
  for (auto _ : state) {
    extract(ground);
    benchmark::DoNotOptimize(ground.data());
  }
  state.counters["points"] = static_cast<double>(scan()->size());
  state.counters["ground"] = static_cast<double>(ground.size());
}

void BM_HoughGroundSegmentation(benchmark::State& state) {
  HoughGroundSegmentation<pcl::PointXYZ> seg(settings());
  seg.setInputCloud(scan());
  timeGroundExtraction(state, [&](pcl::Indices& ground) { seg.filter(ground); });
  state.counters["cells"] = static_cast<double>(seg.getResult().cells);
}

/// \brief What a one-scan-per-process run pays: a new segmentation (constructed in the timed
/// region) and its first scan, buffers grown from nothing (issue 28: within 2x the warm scan).
void BM_HoughGroundSegmentationFirstScan(benchmark::State& state) {
  std::size_t cells = 0;
  timeGroundExtraction(state, [&](pcl::Indices& ground) {
    HoughGroundSegmentation<pcl::PointXYZ> seg(settings());
    seg.setInputCloud(scan());
    seg.filter(ground);
    cells = seg.getResult().cells;
  });
  state.counters["cells"] = static_cast<double>(cells);
}

void BM_ProgressiveMorphologicalFilter(benchmark::State& state) {
  pcl::ProgressiveMorphologicalFilter<pcl::PointXYZ> pmf;  // the PCL tutorial's settings
  pmf.setInputCloud(scan());
  pmf.setMaxWindowSize(20);
  pmf.setSlope(1.0f);
  pmf.setInitialDistance(0.5f);
  pmf.setMaxDistance(3.0f);
  timeGroundExtraction(state, [&](pcl::Indices& ground) { pmf.extract(ground); });
}

void BM_RansacPlane(benchmark::State& state) {
  pcl::SACSegmentation<pcl::PointXYZ> seg;
  seg.setModelType(pcl::SACMODEL_PLANE);
  seg.setMethodType(pcl::SAC_RANSAC);
  seg.setDistanceThreshold(0.2);
  seg.setMaxIterations(1000);
  seg.setInputCloud(scan());
  pcl::PointIndices inliers;
  pcl::ModelCoefficients coefficients;
  for (auto _ : state) {
    seg.segment(inliers, coefficients);
    benchmark::DoNotOptimize(inliers.indices.data());
  }
  state.counters["points"] = static_cast<double>(scan()->size());
  state.counters["ground"] = static_cast<double>(inliers.indices.size());
}

/// \brief 1,000 scans through one segmentation: allocations per scan after the first, and the
/// resident set's growth over them (both should be 0).
void BM_GroundMemoryOver1000Scans(benchmark::State& state) {
  HoughGroundSegmentation<pcl::PointXYZ> seg(settings());
  seg.setInputCloud(scan());
  pcl::Indices ground;
  seg.filter(ground);  // the first scan sizes the buffers
  auto rssKb = [] {
    std::ifstream status("/proc/self/status");
    for (std::string line; std::getline(status, line);)
      if (line.rfind("VmRSS:", 0) == 0) return std::stod(line.substr(6));
    return 0.0;
  };
  double allocations = 0, growth = 0;
  for (auto _ : state) {
    const double rss0 = rssKb();
    const std::size_t a0 = g_allocations.load();
    for (int k = 0; k < 1000; ++k) seg.filter(ground);
    allocations = static_cast<double>(g_allocations.load() - a0) / 1000.0;
    growth = rssKb() - rss0;
  }
  state.counters["allocs_per_scan"] = allocations;
  state.counters["rss_growth_kB"] = growth;
}

/// \brief The Hough classifier (9 deg, the KITTI distance axis) on the same scan.
void BM_ClassifyWholeScan(benchmark::State& state) {
  HoughClassifierSettings p;
  p.mount.height = kHeight;
  p.space.d_min = -2.5;
  p.space.d_max = 0.5;
  HoughPlaneClassifier<pcl::PointXYZ> classifier(p);
  classifier.setInputCloud(scan());
  TerrainClassification result;
  for (auto _ : state) {
    classifier.classify(result);
    benchmark::DoNotOptimize(&result);
  }
  state.counters["points"] = static_cast<double>(scan()->size());
}
}  // namespace

BENCHMARK(BM_HoughGroundSegmentation)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_HoughGroundSegmentationFirstScan)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ProgressiveMorphologicalFilter)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);  // minutes per scan
BENCHMARK(BM_RansacPlane)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GroundMemoryOver1000Scans)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_ClassifyWholeScan)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
