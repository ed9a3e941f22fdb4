// Issue 28 speed target: a stepfield frame (heightfield, masked Sobel, grid Radon transform,
// blocks) <= 5 ms on one core for the 25,344-point frames of samples/map, and the map tool's frame
// (plus matching and merging) <= 6 ms.
//
// BM_StepfieldFrame/i: BlockTerrainExtractor::extract of samples/map/frame_0i.pcd (loaded once,
// outside the timed region), the mount of samples/map/make_samples.sh. BM_StepfieldMapDrive: the
// six frames extracted and merged into a BlockTerrainMap (the map tool's work but for the driving
// features), time per frame. BM_GridRadonTransform: compute() over the edge points of frame_00
// (the first pass); BM_GridRadonTransformReference: the same votes as compute() gave them before
// issue 28, fmod (wrapPositive) per point and angle through wrapped() and bin(), checked equal
// to compute() before timing. BM_GridCellOf / BM_GridCellOfReference: the cell of every
// heightfield cell centre through GridFrame (cos, sin once) and through GridPose::cellOf (cos and
// sin per call, as the segmenter's loops did).
#include <pcl_terrain/common/angles.h>
#include <pcl_terrain/common/cloud_io.h>
#include <pcl_terrain/stepfield/block_terrain_extractor.h>
#include <pcl_terrain/stepfield/block_terrain_map.h>
#include <pcl_terrain/stepfield/grid_radon_transform.h>
// Absent before issue 28: this file also builds on that tree, for before/after runs.
#if __has_include(<pcl_terrain/stepfield/grid_frame.h>)
#include <pcl_terrain/stepfield/grid_frame.h>
#define PCL_TERRAIN_BENCH_GRID_FRAME 1
#endif

#include <benchmark/benchmark.h>

#include <cstdint>
#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

using namespace pcl_terrain;

namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZ>;

constexpr int kFrames = 6;

// samples/map beside the source (PCL_TERRAIN_SOURCE_DIR overrides).
Cloud::ConstPtr loadFrame(int i) {
  const char* src = std::getenv("PCL_TERRAIN_SOURCE_DIR");
  const std::string path = std::string(src ? src : PCL_TERRAIN_SOURCE_DIR) +
                           "/samples/map/frame_0" + std::to_string(i) + ".pcd";
  auto cloud = std::make_shared<Cloud>();
  std::string error;
  if (!io::loadFrameCloud(path, *cloud, error)) throw std::runtime_error(path + ": " + error);
  return cloud;
}

// The SR-3000 of samples/map: 0.75 m up, pitched 40 deg down.
BlockExtractionSettings sampleSettings() {
  BlockExtractionSettings s;
  s.mount.height = 0.75;
  s.mount.pitch = deg2rad(40.0);
  return s;
}

void BM_StepfieldFrame(benchmark::State& state) {
  const Cloud::ConstPtr cloud = loadFrame(static_cast<int>(state.range(0)));
  const BlockTerrainExtractor extractor(sampleSettings());
  std::size_t blocks = 0;
  for (auto _ : state) {
    const BlockExtraction ex = extractor.extract(cloud);
    if (!ex.found()) state.SkipWithError("no grid found");
    blocks = ex.blocks.size();
    benchmark::DoNotOptimize(ex);
  }
  state.counters["points"] = static_cast<double>(cloud->size());
  state.counters["blocks"] = static_cast<double>(blocks);
}
BENCHMARK(BM_StepfieldFrame)->DenseRange(0, kFrames - 1)->Unit(benchmark::kMillisecond);

void BM_StepfieldMapDrive(benchmark::State& state) {
  std::vector<Cloud::ConstPtr> clouds;
  for (int i = 0; i < kFrames; ++i) clouds.push_back(loadFrame(i));
  const BlockTerrainExtractor extractor(sampleSettings());
  std::size_t map_blocks = 0;
  for (auto _ : state) {
    BlockTerrainMap map;
    for (const Cloud::ConstPtr& cloud : clouds) {
      const BlockExtraction ex = extractor.extract(cloud);
      if (!ex.found()) {
        state.SkipWithError("no grid found");
        break;
      }
      std::vector<Block> blocks;
      for (const Block& b : ex.blocks)
        if (b.grid == 0) blocks.push_back(b);  // the map follows the strongest grid
      benchmark::DoNotOptimize(map.update(blocks, ex.grids.front().pose));
    }
    map_blocks = map.size();
  }
  state.counters["map_blocks"] = static_cast<double>(map_blocks);
  // Per frame, as the tools report time_ms.
  state.SetItemsProcessed(state.iterations() * kFrames);
}
BENCHMARK(BM_StepfieldMapDrive)->Unit(benchmark::kMillisecond);

// The first-pass Radon input of frame_00: every edge point.
std::vector<Eigen::Vector2f> edgePoints() {
  BlockTerrainExtractor extractor(sampleSettings());
  extractor.setKeepMaps(true);
  const BlockExtraction ex = extractor.extract(loadFrame(0));
  if (!ex.transform) throw std::runtime_error("frame_00: no Radon transform");
  return ex.transform->points();
}

// Votes as compute() gave them before issue 28 (fmod per point and angle).
void referenceVotes(const GridRadonTransform& t, const std::vector<Eigen::Vector2f>& points,
                    std::vector<std::uint32_t>& rows, std::vector<std::uint32_t>& cols) {
  const int n = t.numOffsets();
  rows.assign(static_cast<std::size_t>(t.numTheta()) * n, 0u);
  cols.assign(rows.size(), 0u);
  for (int it = 0; it < t.numTheta(); ++it)
    for (const Eigen::Vector2f& p : points) {
      const Eigen::Vector2d w = t.wrapped(p, it);
      ++rows[it * n + t.bin(w.x())];
      ++cols[it * n + t.bin(w.y())];
    }
}

bool sameVotes(const GridRadonTransform& t, const std::vector<std::uint32_t>& rows,
               const std::vector<std::uint32_t>& cols) {
  const int n = t.numOffsets();
  for (int it = 0; it < t.numTheta(); ++it)
    for (int k = 0; k < n; ++k)
      if (t.rowVotes(it, k) != rows[it * n + k] || t.columnVotes(it, k) != cols[it * n + k])
        return false;
  return true;
}

void BM_GridRadonTransform(benchmark::State& state) {
  const std::vector<Eigen::Vector2f> points = edgePoints();
  GridRadonTransform t;
  for (auto _ : state) {
    t.compute(points);
    benchmark::DoNotOptimize(t.rowVotes(0, 0));
  }
  std::vector<std::uint32_t> rows, cols;
  referenceVotes(t, points, rows, cols);
  if (!sameVotes(t, rows, cols)) state.SkipWithError("votes differ from the reference");
  state.counters["points"] = static_cast<double>(points.size());
}
BENCHMARK(BM_GridRadonTransform)->Unit(benchmark::kMillisecond);

void BM_GridRadonTransformReference(benchmark::State& state) {
  const std::vector<Eigen::Vector2f> points = edgePoints();
  GridRadonTransform t;
  t.compute(points);
  std::vector<std::uint32_t> rows, cols;
  for (auto _ : state) {
    referenceVotes(t, points, rows, cols);
    benchmark::DoNotOptimize(rows.data());
  }
  if (!sameVotes(t, rows, cols)) state.SkipWithError("votes differ from compute()");
  state.counters["points"] = static_cast<double>(points.size());
}
BENCHMARK(BM_GridRadonTransformReference)->Unit(benchmark::kMillisecond);

// Heightfield cell centres of a frame-sized field (2 m square at 6 mm) and a 25 deg grid.
constexpr int kCells = 333;
constexpr double kRes = 0.006;
const GridPose kGrid{25.0 * M_PI / 180.0, 0.031, 0.047, 0.09};

template <typename Locate>
std::int64_t sumOfCells(const Locate& cellOf) {
  std::int64_t sum = 0;
  for (int iy = 0; iy < kCells; ++iy)
    for (int ix = 0; ix < kCells; ++ix) {
      const Eigen::Vector2i ab = cellOf(Eigen::Vector2d((ix + 0.5) * kRes, (iy + 0.5) * kRes));
      sum += ab.x() * 1000 + ab.y();
    }
  return sum;
}

#ifdef PCL_TERRAIN_BENCH_GRID_FRAME
void BM_GridCellOf(benchmark::State& state) {
  const std::int64_t expected =
      sumOfCells([](const Eigen::Vector2d& p) { return kGrid.cellOf(p); });
  for (auto _ : state) {
    const GridFrame frame(kGrid);
    const std::int64_t sum = sumOfCells([&](const Eigen::Vector2d& p) { return frame.cellOf(p); });
    if (sum != expected) state.SkipWithError("cells differ from GridPose::cellOf");
    benchmark::DoNotOptimize(sum);
  }
}
BENCHMARK(BM_GridCellOf)->Unit(benchmark::kMillisecond);
#endif

void BM_GridCellOfReference(benchmark::State& state) {
  for (auto _ : state)
    benchmark::DoNotOptimize(sumOfCells([](const Eigen::Vector2d& p) { return kGrid.cellOf(p); }));
}
BENCHMARK(BM_GridCellOfReference)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
