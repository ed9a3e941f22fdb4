// Issue #6 speed target: match two 20x20 block models brute force plus merge, <= 5 ms.
//
// BM_MatchAndMerge: BlockTerrainMap::update (BlockMatcher + merge) of a 20x20 frame into a map
// holding one 20x20 frame (copying the map each iteration is included). BM_Match: BlockMatcher
// alone. BM_LiteralMatchAndMerge: the baseline, the seed's description taken literally and written
// straightforwardly: every rotation and every shift of the full range, the old block under each new
// block looked up in a std::map, the two centroids in one pass and the mean |difference| in a
// second, the amount of motion as the weight, then a running-mean merge into the std::map.
// BM_MatchAndMergeLargeMap: the same frame into a 120 x 120 map, with and without match_radius.
// Argument: the minimum overlap fraction in percent (30 = the default; 0 = only the 6-block
// minimum, so nearly every placement is scored: the worst case). Both sides use the same rule.
#include <pcl_terrain/stepfield/block_matcher.h>
#include <pcl_terrain/stepfield/block_terrain_map.h>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <utility>
#include <vector>

using namespace pcl_terrain;

namespace {

constexpr int kSide = 20;               // blocks per side of each model
constexpr int kField = 26;              // side of the random field both models are cut from
constexpr std::size_t kMinOverlap = 6;  // BlockMatcher's default
// Cells of the merged map: 400 + 400 - the 17 x 18 both models see.
constexpr std::size_t kUnion = 2 * kSide * kSide - 17 * 18;

struct Models {
  std::vector<Block> old_blocks, new_blocks;
  GridPose old_grid{0.2, 0.03, 0.05, 0.09}, new_grid{0.25, 0.01, 0.07, 0.09};
};

// The old model sees field cells [0, 20)^2, the new one [3, 23) x [2, 22) with its grid indices
// turned a quarter (so the right answer is rotation 1, shift (3, 2)), heights with 4 mm noise.
Models makeModels() {
  Models m;
  std::mt19937 rng(42);
  const double levels[] = {0.05, 0.1, 0.2, 0.3, 0.4};
  std::uniform_int_distribution<int> pick(0, 4);
  std::normal_distribution<double> noise(0.0, 0.004);
  std::vector<double> field(kField * kField);
  for (double& h : field) h = levels[pick(rng)];
  for (int b = 0; b < kSide; ++b)
    for (int a = 0; a < kSide; ++a) {
      Block o;
      o.a = a;
      o.b = b;
      o.height = field[b * kField + a];
      o.support = 200;
      m.old_blocks.push_back(o);
      Block n = o;
      const Eigen::Vector2i ab = rotateCell(a, b, 3);
      n.a = ab.x();
      n.b = ab.y();
      n.height = field[(b + 2) * kField + a + 3] + noise(rng);
      m.new_blocks.push_back(n);
    }
  return m;
}

std::size_t needFor(int fraction_percent) {
  return std::max<std::size_t>(
      kMinOverlap, static_cast<std::size_t>(std::ceil(fraction_percent / 100.0 * kSide * kSide)));
}

struct LiteralResult {
  double cost = std::numeric_limits<double>::infinity();
  int rotation = 0, sa = 0, sb = 0;
  double height_offset = 0.0;
};

struct LiteralCell {
  double height = 0.0, weight = 0.0;
};

LiteralResult literalMatch(const std::map<std::pair<int, int>, LiteralCell>& old_cells,
                           const Models& m, std::size_t need) {
  const MotionPrior prior = amountOfMotionPrior();
  LiteralResult best;
  const int range = 2 * kSide;
  for (int q = 0; q < 4; ++q)
    for (int sb = -range; sb <= range; ++sb)
      for (int sa = -range; sa <= range; ++sa) {
        double sum_new = 0, sum_old = 0;
        std::size_t n = 0;
        for (const Block& b : m.new_blocks) {
          const Eigen::Vector2i ab = rotateCell(b.a, b.b, q) + Eigen::Vector2i(sa, sb);
          const auto it = old_cells.find({ab.x(), ab.y()});
          if (it == old_cells.end()) continue;
          sum_new += b.height;
          sum_old += it->second.height;
          ++n;
        }
        if (n < need) continue;
        const double mean_new = sum_new / n, mean_old = sum_old / n;
        double diff = 0;
        for (const Block& b : m.new_blocks) {
          const Eigen::Vector2i ab = rotateCell(b.a, b.b, q) + Eigen::Vector2i(sa, sb);
          const auto it = old_cells.find({ab.x(), ab.y()});
          if (it == old_cells.end()) continue;
          diff += std::abs((b.height - mean_new) - (it->second.height - mean_old));
        }
        const double cost =
            diff / n + prior(poseFromPlacement(m.old_grid, m.new_grid, q, {sa, sb}));
        if (cost < best.cost) best = {cost, q, sa, sb, mean_old - mean_new};
      }
  return best;
}

void literalMerge(std::map<std::pair<int, int>, LiteralCell>& cells, const Models& m,
                  const LiteralResult& r) {
  for (const Block& b : m.new_blocks) {
    const Eigen::Vector2i ab = rotateCell(b.a, b.b, r.rotation) + Eigen::Vector2i(r.sa, r.sb);
    LiteralCell& c = cells[{ab.x(), ab.y()}];
    const double w = static_cast<double>(b.support);
    c.height = (c.weight * c.height + w * (b.height + r.height_offset)) / (c.weight + w);
    c.weight += w;
  }
}

void BM_MatchAndMerge(benchmark::State& state) {
  const Models m = makeModels();
  BlockTerrainMap initial;
  initial.matcher().setMinOverlapFraction(state.range(0) / 100.0);
  initial.update(m.old_blocks, m.old_grid);
  for (auto _ : state) {
    BlockTerrainMap map = initial;
    const MapUpdate u = map.update(m.new_blocks, m.new_grid);
    if (u.status != MapUpdateStatus::Merged || u.match.rotation != 1 ||
        u.match.shift != Eigen::Vector2i(3, 2) || map.size() != kUnion)
      state.SkipWithError("wrong match or merge");
    benchmark::DoNotOptimize(u);
  }
}
BENCHMARK(BM_MatchAndMerge)->Arg(30)->Arg(0)->Unit(benchmark::kMillisecond);

// A 20x20 frame into a map of about 120 x 120 blocks (10.8 m square, robot at its corner; the
// 26 x 26 corner holds only the old model's 20 x 20, as the frame reaches past it): arg 1 matches
// only the map blocks within the default match_radius (4 m), arg 0 the whole map.
void BM_MatchAndMergeLargeMap(benchmark::State& state) {
  const Models m = makeModels();
  std::mt19937 rng(43);
  std::uniform_real_distribution<double> level(0.0, 0.4);
  std::vector<Block> big = m.old_blocks;  // keeps the 20 x 20 corner the frame matches
  for (int b = 0; b < 120; ++b)
    for (int a = 0; a < 120; ++a)
      if (a >= kField ||
          b >= kField) {  // the frame's cells beyond the 20 x 20 corner stay unmapped
        Block o;
        o.a = a;
        o.b = b;
        o.height = level(rng);
        o.support = 200;
        big.push_back(o);
      }
  BlockTerrainMapSettings settings;
  if (state.range(0) == 0) settings.match_radius = 0.0;
  BlockTerrainMap initial(settings);
  initial.update(big, m.old_grid);
  for (auto _ : state) {
    BlockTerrainMap map = initial;
    const MapUpdate u = map.update(m.new_blocks, m.new_grid);
    if (u.status != MapUpdateStatus::Merged || u.match.rotation != 1 ||
        u.match.shift != Eigen::Vector2i(3, 2))
      state.SkipWithError("wrong match");
    benchmark::DoNotOptimize(u);
  }
}
BENCHMARK(BM_MatchAndMergeLargeMap)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond);

void BM_Match(benchmark::State& state) {
  const Models m = makeModels();
  BlockMatcher matcher;
  matcher.setMinOverlapFraction(state.range(0) / 100.0);
  std::size_t placements = 0;
  for (auto _ : state) {
    const BlockMatch r = matcher.match(m.old_blocks, m.old_grid, m.new_blocks, m.new_grid);
    if (!r.valid || r.rotation != 1 || r.shift != Eigen::Vector2i(3, 2))
      state.SkipWithError("wrong match");
    placements = r.placements;
    benchmark::DoNotOptimize(r);
  }
  state.counters["placements"] = static_cast<double>(placements);
}
BENCHMARK(BM_Match)->Arg(30)->Arg(0)->Unit(benchmark::kMillisecond);

void BM_LiteralMatchAndMerge(benchmark::State& state) {
  const Models m = makeModels();
  std::map<std::pair<int, int>, LiteralCell> initial;
  for (const Block& o : m.old_blocks)
    initial[{o.a, o.b}] = {o.height, static_cast<double>(o.support)};
  const std::size_t need = needFor(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    std::map<std::pair<int, int>, LiteralCell> cells = initial;
    const LiteralResult r = literalMatch(cells, m, need);
    if (r.rotation != 1 || r.sa != 3 || r.sb != 2) state.SkipWithError("baseline: wrong match");
    literalMerge(cells, m, r);
    if (cells.size() != kUnion) state.SkipWithError("baseline: wrong merge");
    benchmark::DoNotOptimize(cells);
  }
}
BENCHMARK(BM_LiteralMatchAndMerge)->Arg(30)->Arg(0)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
