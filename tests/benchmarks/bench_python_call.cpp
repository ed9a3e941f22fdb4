// The C++ side of the Python overhead measurement (issue 14): the call pcl_terrain.classify makes,
// HoughTerrainPipeline::process plus the classify/1 record, on a sample frame given as the first
// argument (bench_python_call.py runs this and the Python call in the same run and compares).
//
//   bench_python_call samples/classify/ramp.pcd --benchmark_repetitions=5
#include <pcl_terrain/common/cloud_io.h>
#include <pcl_terrain/hough/classification_record.h>
#include <pcl_terrain/hough/hough_terrain_pipeline.h>

#include <benchmark/benchmark.h>

#include <cstdio>
#include <string>

namespace {

std::string g_frame;

pcl_terrain::HoughTerrainSettings sampleSettings() {
  pcl_terrain::HoughTerrainSettings s;  // what pcl_terrain.classify(points, sensor_pitch=20) sets
  s.classifier.mount.height = 0.5;
  s.classifier.mount.pitch = pcl_terrain::deg2rad(20.0);
  return s;
}

void BM_ClassifyRecord(benchmark::State& state) {
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  std::string error;
  if (!pcl_terrain::io::loadCloud(g_frame, *cloud, error)) {
    state.SkipWithError(error.c_str());
    return;
  }
  const pcl_terrain::HoughTerrainSettings settings = sampleSettings();
  // One pipeline for every frame, as a C++ user runs it (and as the Python module keeps one).
  pcl_terrain::HoughTerrainPipeline<pcl::PointXYZ> pipeline(settings);
  for (auto _ : state) {
    const pcl_terrain::HoughTerrainResult r = pipeline.process(cloud);
    nlohmann::json record =
        pcl_terrain::toClassifyRecord("<array>", r.classification, settings.classifier.mount,
                                      static_cast<long>(r.drivable.size()));
    benchmark::DoNotOptimize(record);
  }
  state.counters["points"] = static_cast<double>(cloud->size());
}
BENCHMARK(BM_ClassifyRecord)->Unit(benchmark::kMicrosecond);

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || argv[1][0] == '-') {
    std::fprintf(stderr, "usage: bench_python_call FRAME.pcd [benchmark options]\n");
    return 2;
  }
  g_frame = argv[1];
  argv[1] = argv[0];
  ++argv;
  --argc;
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  return 0;
}
