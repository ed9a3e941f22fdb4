// Plane-Hough voting speed on one simulated 176x144 time-of-flight frame, single thread, with the
// two baselines of issue 2 measured in the same run: the literal reference kernel and PCL's RANSAC
// plane fit (pcl::SACSegmentation, SACMODEL_PLANE, SAC_RANSAC, 0.05 m, 1000 iterations).
// Each voting benchmark also checks its accumulator against the reference ("identical" = 1).
//
//   bench_hough_voting --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <pcl_terrain/hough/plane_hough_space.h>

#include "support/synthetic_clouds.h"

#include <benchmark/benchmark.h>
#include <pcl/ModelCoefficients.h>
#include <pcl/PointIndices.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/segmentation/sac_segmentation.h>

#if PCL_TERRAIN_BENCH_CLASSIFIER
#include <pcl_terrain/hough/hough_plane_classifier.h>
#endif

#include <Eigen/Geometry>

#include <cmath>
#include <map>
#include <string>
#include <vector>

using namespace pcl_terrain;

namespace {

/// \brief Sensor 0.5 m above a flat floor, pitched down 30 deg so that every ray of the
/// 47 x 39 deg field of view meets the floor inside the 7.5 m range: all 25,344 pixels are valid.
synthetic::SensorSpec frameSensor() {
  synthetic::SensorSpec s;  // 176 x 144, SR-3000 field of view
  s.pitch_deg = 30.0;
  s.noise_sigma = 0.005;  // 5 mm at 1 m, growing with range
  return s;
}

struct Frame {
  pcl::PointCloud<pcl::PointXYZ>::Ptr robot;   // finite points, levelled robot frame
  pcl::PointCloud<pcl::PointXYZ>::Ptr sensor;  // the organised frame in the sensor frame
  std::vector<float> x, y, z;                  // robot-frame coordinates for the kernels
};

/// \brief The frame every benchmark uses; scene 0 = floor, 1 = floor with random boxes (clutter).
const Frame& frame(int scene) {
  static std::map<int, Frame> frames;
  auto it = frames.find(scene);
  if (it != frames.end()) return it->second;
  const synthetic::HeightField terrain =
      scene == 0 ? synthetic::floorScene(0.5f) : synthetic::clutterScene(0.5f, 7);
  Frame f;
  f.robot.reset(new pcl::PointCloud<pcl::PointXYZ>);
  f.sensor.reset(new pcl::PointCloud<pcl::PointXYZ>(
      synthetic::renderHeightField(terrain, frameSensor(), 42, /*sensor_frame=*/true)));
  const pcl::PointCloud<pcl::PointXYZ> levelled =
      synthetic::renderHeightField(terrain, frameSensor(), 42, /*sensor_frame=*/false);
  for (const auto& p : levelled) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) continue;
    f.robot->push_back(p);
    f.x.push_back(p.x);
    f.y.push_back(p.y);
    f.z.push_back(p.z);
  }
  return frames.emplace(scene, std::move(f)).first->second;
}

HoughSpaceSettings spaceAt(double deg) {
  HoughSpaceSettings p;  // seed defaults: rho_x [-45, 18], rho_y [-45, 45], d [-1, 2) at 0.1 m
  p.angular_resolution = deg2rad(deg);
  return p;
}

/// \brief Reference accumulator per (scene, resolution), computed once.
const std::vector<std::uint32_t>& referenceCounts(int scene, double deg) {
  static std::map<std::pair<int, double>, std::vector<std::uint32_t>> cache;
  auto it = cache.find({scene, deg});
  if (it != cache.end()) return it->second;
  const Frame& f = frame(scene);
  PlaneHoughSpace space(spaceAt(deg));
  space.vote(f.x.data(), f.y.data(), f.z.data(), f.x.size(), VoteKernel::Reference);
  return cache.emplace(std::make_pair(scene, deg), space.counts()).first->second;
}

/// \brief args: kernel, resolution [deg], scene.
void BM_Vote(benchmark::State& state) {
  const auto kernel = static_cast<VoteKernel>(state.range(0));
  const double deg = static_cast<double>(state.range(1));
  const int scene = static_cast<int>(state.range(2));
  if (!voteKernelSupported(kernel)) {
    state.SkipWithError("kernel not supported on this CPU");
    return;
  }
  const Frame& f = frame(scene);
  PlaneHoughSpace space(spaceAt(deg));
  for (auto _ : state) {
    space.reset();
    space.vote(f.x.data(), f.y.data(), f.z.data(), f.x.size(), kernel);
    benchmark::DoNotOptimize(space.counts().data());
    benchmark::ClobberMemory();
  }
  const double votes = static_cast<double>(f.x.size()) * static_cast<double>(space.numAnglePairs());
  state.counters["votes/s"] = benchmark::Counter(votes * static_cast<double>(state.iterations()),
                                                 benchmark::Counter::kIsRate);
  state.counters["points"] = static_cast<double>(f.x.size());
  state.counters["identical"] = space.counts() == referenceCounts(scene, deg) ? 1 : 0;
  state.SetLabel(std::string(toString(kernel)) + " " + std::to_string(static_cast<int>(deg)) +
                 " deg" + (scene == 0 ? " floor" : " clutter"));
}

/// \brief PCL's RANSAC plane on the same (finite, robot-frame) points. arg: scene.
void BM_RansacPlane(benchmark::State& state) {
  const Frame& f = frame(static_cast<int>(state.range(0)));
  pcl::SACSegmentation<pcl::PointXYZ> seg;  // optimize_coefficients left at PCL's default (true)
  seg.setModelType(pcl::SACMODEL_PLANE);
  seg.setMethodType(pcl::SAC_RANSAC);
  seg.setDistanceThreshold(0.05);
  seg.setMaxIterations(1000);
  seg.setInputCloud(f.robot);
  pcl::PointIndices inliers;
  pcl::ModelCoefficients coefficients;
  for (auto _ : state) {
    seg.segment(inliers, coefficients);
    benchmark::DoNotOptimize(inliers.indices.data());
  }
  state.counters["points"] = static_cast<double>(f.robot->size());
  state.counters["inliers"] = static_cast<double>(inliers.indices.size());
  state.SetLabel(state.range(0) == 0 ? "floor" : "clutter");
}

#if PCL_TERRAIN_BENCH_CLASSIFIER
/// \brief The whole classify() (level, vote, Algorithm 3, plane refinement) at resolution_deg with
/// a preset ("paper": the seed's tree; "extended": plus the obstacle check and ramp typing).
void classifyAt(benchmark::State& state, double resolution_deg, const char* preset = "paper") {
  const Frame& f = frame(static_cast<int>(state.range(0)));
  HoughClassifierSettings params = HoughClassifierSettings::preset(preset);
  params.space = spaceAt(resolution_deg);
  params.mount.height = 0.5;
  params.mount.pitch = deg2rad(frameSensor().pitch_deg);
  HoughPlaneClassifier<pcl::PointXYZ> classifier(params);
  classifier.setInputCloud(f.sensor);
  TerrainClassification result;
  for (auto _ : state) {
    classifier.classify(result);
    benchmark::DoNotOptimize(&result);
  }
  state.counters["points"] = static_cast<double>(f.x.size());
  state.SetLabel(state.range(0) == 0 ? "floor" : "clutter");
}
/// \brief The seed's drivability setting, compared with RANSAC (issue 2: at least 10x faster).
void BM_Classify45(benchmark::State& state) {
  classifyAt(state, 45.0);
}
BENCHMARK(BM_Classify45)->ArgName("scene")->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
/// \brief The seed's finest resolution (its Table 8: 158 ms per frame; issue 2: at most 0.5 ms).
void BM_Classify9(benchmark::State& state) {
  classifyAt(state, 9.0);
}
BENCHMARK(BM_Classify9)->ArgName("scene")->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
/// \brief The extended preset at 45 deg: what the obstacle check costs on top of BM_Classify45.
void BM_Classify45Extended(benchmark::State& state) {
  classifyAt(state, 45.0, "extended");
}
BENCHMARK(BM_Classify45Extended)->ArgName("scene")->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
/// \brief The extended preset at 9 deg, beside BM_Classify9.
void BM_Classify9Extended(benchmark::State& state) {
  classifyAt(state, 9.0, "extended");
}
BENCHMARK(BM_Classify9Extended)->ArgName("scene")->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
#endif

/// \brief classify() without the plane refinement: level the sensor-frame organised cloud (the
/// mount's pitch, finite points only), vote (Auto kernel), maxBin and binsAbove(t_m). arg: scene.
void BM_LevelVotePeaks45(benchmark::State& state) {
  const Frame& f = frame(static_cast<int>(state.range(0)));
  PlaneHoughSpace space(spaceAt(45.0));
  const Eigen::Matrix3f robot_from_sensor =
      Eigen::AngleAxisf(static_cast<float>(deg2rad(frameSensor().pitch_deg)),
                        Eigen::Vector3f::UnitY())
          .toRotationMatrix();
  std::vector<float> x(f.sensor->size()), y(f.sensor->size()), z(f.sensor->size());
  std::size_t n = 0;
  for (auto _ : state) {
    n = 0;
    for (const auto& p : *f.sensor) {
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) continue;
      const Eigen::Vector3f q = robot_from_sensor * Eigen::Vector3f(p.x, p.y, p.z);
      x[n] = q.x();
      y[n] = q.y();
      z[n] = q.z();
      ++n;
    }
    space.reset();
    space.vote(x.data(), y.data(), z.data(), n);
    const HoughBin top = space.maxBin();
    const std::size_t peaks = space.binsAbove(2.0 / 3.0);
    benchmark::DoNotOptimize(top);
    benchmark::DoNotOptimize(peaks);
  }
  state.counters["points"] = static_cast<double>(n);
  state.SetLabel(state.range(0) == 0 ? "floor" : "clutter");
}

void voteArgs(benchmark::internal::Benchmark* b) {
  b->ArgNames({"kernel", "deg", "scene"});
  for (int deg : {45, 15, 9, 1}) {
    for (VoteKernel k : {VoteKernel::Portable, VoteKernel::Avx2, VoteKernel::Avx512}) {
      b->Args({static_cast<int>(k), deg, 0});
    }
  }
}

}  // namespace

// The literal reference: a fixed small iteration count at 1 deg, where one frame takes ~1 s.
BENCHMARK(BM_Vote)
    ->Args({static_cast<int>(VoteKernel::Reference), 45, 0})
    ->Args({static_cast<int>(VoteKernel::Reference), 15, 0})
    ->Args({static_cast<int>(VoteKernel::Reference), 9, 0})
    ->ArgNames({"kernel", "deg", "scene"})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Vote)
    ->Args({static_cast<int>(VoteKernel::Reference), 1, 0})
    ->ArgNames({"kernel", "deg", "scene"})
    ->Iterations(2)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Vote)->Apply(voteArgs)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_LevelVotePeaks45)->ArgName("scene")->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_RansacPlane)->ArgName("scene")->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
