// The 15 ISPRS airborne filter-test samples (../shared/data, read in place; skipped when absent):
// HoughGroundSegmentation's survey preset and pcl::ProgressiveMorphologicalFilter (the PCL
// tutorial's settings, which the tutorial runs on samp11) in the same run, each with its type I,
// type II and total error as counters, one thread.
//
//   bench_ground_isprs --benchmark_counters_tabular=true
#include <pcl_terrain/common/cloud_io.h>
#include <pcl_terrain/ground/hough_ground_segmentation.h>

#include "support/ground_scoring.h"

#include <benchmark/benchmark.h>
#include <pcl/segmentation/progressive_morphological_filter.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include "support/test_files.h"

using namespace pcl_terrain;

namespace {
const char* const kSamples[] = {"11", "12", "21", "22", "23", "24", "31", "41",
                                "42", "51", "52", "53", "54", "61", "71"};

struct Sample {
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud;
  std::vector<std::uint8_t> truth;  // 1 ground
};

const Sample* sample(int k) {
  static std::map<int, Sample> cache;
  if (auto it = cache.find(k); it != cache.end()) return &it->second;
  const std::string dir = test::sharedDataPath("pointclouds/isprs_filtertest_pcd/samp");
  Sample s;
  s.cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  pcl::PointCloud<pcl::PointXYZ> ground;
  Eigen::Vector3d offset;
  std::string error;
  if (!io::loadCheckedCloud(dir + kSamples[k] + "-utm.pcd", *s.cloud, offset, error) ||
      !io::loadCheckedCloud(dir + kSamples[k] + "-utm-ground.pcd", ground, offset, error))
    return nullptr;
  s.truth.assign(s.cloud->size(), 0);
  std::fill(s.truth.begin(), s.truth.begin() + static_cast<long>(ground.size()), 1);
  return &cache.emplace(k, std::move(s)).first->second;
}

void report(benchmark::State& state, const Sample& s, const std::vector<std::uint8_t>& predicted) {
  const test::IsprsErrors e = test::isprsErrors(s.truth, predicted);
  state.counters["type1_pct"] = 100.0 * e.type1;
  state.counters["type2_pct"] = 100.0 * e.type2;
  state.counters["total_pct"] = 100.0 * e.total;
  state.counters["points"] = static_cast<double>(s.cloud->size());
  state.SetLabel(std::string("samp") + kSamples[state.range(0)]);
}

void BM_IsprsHoughSurvey(benchmark::State& state) {
  const Sample* s = sample(static_cast<int>(state.range(0)));
  if (!s) return state.SkipWithError("ISPRS samples not present (../shared/data)");
  HoughGroundSegmentation<pcl::PointXYZ> seg(GroundSegmentationSettings::preset("survey"));
  seg.setInputCloud(s->cloud);
  pcl::Indices ground;
  for (auto _ : state) seg.filter(ground);
  std::vector<std::uint8_t> predicted(s->cloud->size(), 0);
  for (const auto i : ground) predicted[i] = 1;
  report(state, *s, predicted);
}

void BM_IsprsProgressiveMorphologicalFilter(benchmark::State& state) {
  const Sample* s = sample(static_cast<int>(state.range(0)));
  if (!s) return state.SkipWithError("ISPRS samples not present (../shared/data)");
  pcl::ProgressiveMorphologicalFilter<pcl::PointXYZ> pmf;
  pmf.setInputCloud(s->cloud);
  pmf.setMaxWindowSize(20);
  pmf.setSlope(1.0f);
  pmf.setInitialDistance(0.5f);
  pmf.setMaxDistance(3.0f);
  pcl::Indices ground;
  for (auto _ : state) pmf.extract(ground);
  std::vector<std::uint8_t> predicted(s->cloud->size(), 0);
  for (const auto i : ground) predicted[i] = 1;
  report(state, *s, predicted);
}
}  // namespace

BENCHMARK(BM_IsprsHoughSurvey)->DenseRange(0, 14)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_IsprsProgressiveMorphologicalFilter)
    ->DenseRange(0, 14)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

BENCHMARK_MAIN();
