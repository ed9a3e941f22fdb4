// Simulation speed of one frame per sensor and scene (issue 3: a 176x144 frame well under 50 ms).
#include <pcl_terrain/common/angles.h>
#include <pcl_terrain/sim/scene_library.h>
#include <pcl_terrain/sim/simulator.h>

#include <benchmark/benchmark.h>

#include <cmath>

namespace {

using namespace pcl_terrain::sim;

void render(benchmark::State& state, const char* scene_name, const char* sensor_name) {
  const Scene scene = makeScene(scene_name, {}, 1);
  const Simulator sim(makeSensor(sensor_name));
  pcl_terrain::SensorMount m;
  m.height = 0.45;
  m.pitch = pcl_terrain::deg2rad(15.0);
  std::uint64_t seed = 1;
  for (auto _ : state) {
    Snapshot s = sim.render(scene, m, scene.nominal_pose, seed++);
    benchmark::DoNotOptimize(s.robot_cloud.points.data());
  }
  state.counters["pixels"] = static_cast<double>(sim.sensor().size());
}

BENCHMARK_CAPTURE(render, sr3000_lab_floor, "lab_floor", "sr3000")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(render, sr3000_rubble, "rubble", "sr3000")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(render, sr3000_stepfield, "stepfield", "sr3000")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(render, sr3000_bush, "bush", "sr3000")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(render, sr3000_crater_rim, "crater_rim", "sr3000")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(render, stereo_stoc_grass, "grass", "stereo_stoc")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(render, lidar64_rocks, "rocks", "lidar64")->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
