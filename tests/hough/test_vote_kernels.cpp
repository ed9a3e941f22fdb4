// Every voting kernel must give accumulators bit-identical to the literal reference (issue 2).
// The reference is computed once per case and every kernel this CPU supports is compared with it;
// kernels the CPU lacks are reported, not silently passed. Seeds are fixed and printed on failure.
#include <pcl_terrain/hough/plane_hough_space.h>

#include "support/synthetic_clouds.h"

#include <gtest/gtest.h>
#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

using namespace pcl_terrain;

namespace {

struct Soa {
  std::vector<float> x, y, z;
  std::size_t size() const { return x.size(); }
  void push(float px, float py, float pz) {
    x.push_back(px);
    y.push_back(py);
    z.push_back(pz);
  }
};

Soa toSoa(const pcl::PointCloud<pcl::PointXYZ>& c) {
  Soa s;
  for (const auto& p : c) s.push(p.x, p.y, p.z);
  return s;
}

std::vector<std::uint32_t> countsWith(VoteKernel k, const HoughSpaceSettings& p, const Soa& s) {
  PlaneHoughSpace space(p);
  space.vote(s.x.data(), s.y.data(), s.z.data(), s.size(), k);
  return space.counts();
}

const VoteKernel kFastKernels[] = {VoteKernel::Portable, VoteKernel::Avx2, VoteKernel::Avx512,
                                   VoteKernel::Auto};

/// \brief Equal, or the number of differing cells and the first one (vectors are too long to
/// print).
::testing::AssertionResult sameCounts(const std::vector<std::uint32_t>& got,
                                      const std::vector<std::uint32_t>& want) {
  if (got.size() != want.size()) {
    return ::testing::AssertionFailure() << "size " << got.size() << " != " << want.size();
  }
  std::size_t differing = 0, first = 0;
  for (std::size_t i = got.size(); i-- > 0;) {
    if (got[i] != want[i]) {
      ++differing;
      first = i;
    }
  }
  if (differing == 0) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << differing << " cells differ, first at " << first << ": "
                                       << got[first] << " instead of " << want[first];
}

/// \brief Compares every supported fast kernel with the reference on one case; returns the
/// reference.
std::vector<std::uint32_t> expectAllKernelsMatch(const HoughSpaceSettings& p, const Soa& s,
                                                 const std::string& what) {
  const std::vector<std::uint32_t> want = countsWith(VoteKernel::Reference, p, s);
  for (VoteKernel k : kFastKernels) {
    if (!voteKernelSupported(k)) continue;
    EXPECT_TRUE(sameCounts(countsWith(k, p, s), want)) << toString(k) << ": " << what;
  }
  return want;
}

HoughSpaceSettings atResolution(double deg) {
  HoughSpaceSettings p;
  p.angular_resolution = deg2rad(deg);
  return p;
}

std::string describe(const char* what, std::uint32_t seed, double deg, std::size_t n) {
  std::ostringstream o;
  o << what << ", seed " << seed << ", " << deg << " deg, " << n << " points";
  return o.str();
}

std::uint64_t sum(const std::vector<std::uint32_t>& c) {
  std::uint64_t s = 0;
  for (std::uint32_t v : c) s += v;
  return s;
}

/// \brief A small organised range frame (88 x 72) of a scene, with noise and NaN dropouts.
Soa renderSmall(const synthetic::HeightField& terrain, std::uint32_t seed) {
  synthetic::SensorSpec s;
  s.width = 88;
  s.height = 72;
  s.noise_sigma = 0.01;
  s.dropout = 0.02;
  return toSoa(synthetic::renderHeightField(terrain, s, seed));
}

}  // namespace

TEST(VoteKernels, NamesRoundTrip) {
  // The names of --vote-kernel (tests/ground checks the ground grid's cell classes).
  for (VoteKernel k : {VoteKernel::Auto, VoteKernel::Reference, VoteKernel::Portable,
                       VoteKernel::Avx2, VoteKernel::Avx512})
    EXPECT_EQ(pcl_terrain::fromString<VoteKernel>(toString(k)), k) << toString(k);
  EXPECT_EQ(pcl_terrain::fromString<VoteKernel>("sse4"), std::nullopt);
  EXPECT_EQ(pcl_terrain::enumNames<VoteKernel>(),
            (std::vector<std::string>{"auto", "reference", "portable", "avx2", "avx512"}));
}

TEST(VoteKernels, ReportsWhichKernelsThisCpuRuns) {
  for (VoteKernel k : kFastKernels) {
    std::cout << "[ info ] " << toString(k)
              << (voteKernelSupported(k) ? " tested" : " NOT supported here, skipped") << '\n';
  }
  EXPECT_TRUE(voteKernelSupported(VoteKernel::Portable));
  EXPECT_TRUE(voteKernelSupported(bestVoteKernel()));
}

class VoteKernelEquality : public ::testing::TestWithParam<VoteKernel> {};

TEST_P(VoteKernelEquality, MatchesTheLiteralReference) {
  const VoteKernel kernel = GetParam();
  if (!voteKernelSupported(kernel))
    GTEST_SKIP() << toString(kernel) << " not supported on this CPU";
  const std::uint32_t seed = 11;
  const Soa cloud = toSoa(synthetic::randomCloud(3001, seed));
  for (double res : {45.0, 15.0, 9.0, 4.0}) {
    const HoughSpaceSettings p = atResolution(res);
    EXPECT_TRUE(
        sameCounts(countsWith(kernel, p, cloud), countsWith(VoteKernel::Reference, p, cloud)))
        << toString(kernel) << " at " << res << " deg, seed " << seed;
  }
}

INSTANTIATE_TEST_SUITE_P(AllKernels, VoteKernelEquality,
                         ::testing::Values(VoteKernel::Portable, VoteKernel::Avx2,
                                           VoteKernel::Avx512, VoteKernel::Auto),
                         [](const auto& info) { return std::string(toString(info.param)); });

TEST(VoteKernels, RandomCloudsAtEveryResolution) {
  for (std::uint32_t seed : {21u, 22u, 23u}) {
    const Soa cloud = toSoa(synthetic::randomCloud(1000 + 7, seed, 2.5f));
    for (double res : {45.0, 15.0, 9.0, 4.0}) {
      const auto want = expectAllKernelsMatch(atResolution(res), cloud,
                                              describe("random", seed, res, cloud.size()));
      EXPECT_GT(sum(want), 0u) << "the case must cast votes to test anything, seed " << seed;
    }
  }
  // 1 deg: 5824 angle pairs, so a small cloud keeps the reference fast.
  const std::uint32_t seed = 24;
  const Soa cloud = toSoa(synthetic::randomCloud(150, seed, 2.f));
  expectAllKernelsMatch(atResolution(1.0), cloud, describe("random", seed, 1.0, cloud.size()));
}

TEST(VoteKernels, SyntheticFloorRampAndClutterFrames) {
  const std::uint32_t seed = 5;
  struct Scene {
    const char* name;
    synthetic::HeightField terrain;
  };
  const Scene scenes[] = {{"floor", synthetic::floorScene(0.5f)},
                          {"ramp", synthetic::rampScene(0.5f, 1.5f, 15.f)},
                          {"clutter", synthetic::clutterScene(0.5f, seed)}};
  for (const Scene& scene : scenes) {
    const Soa frame = renderSmall(scene.terrain, seed);
    for (double res : {45.0, 9.0}) {
      const auto want = expectAllKernelsMatch(atResolution(res), frame,
                                              describe(scene.name, seed, res, frame.size()));
      EXPECT_GT(sum(want), frame.size() / 2) << scene.name << ", seed " << seed;
    }
  }
}

/// \brief clean, with after every point a copy that has one or all coordinates replaced by bad[].
Soa spoil(const Soa& clean, const std::vector<float>& bad, std::uint32_t seed) {
  Soa dirty;
  std::mt19937 rng(seed);
  for (std::size_t i = 0; i < clean.size(); ++i) {
    dirty.push(clean.x[i], clean.y[i], clean.z[i]);
    const float b = bad[rng() % bad.size()];
    switch (rng() % 4) {
      case 0:
        dirty.push(b, clean.y[i], clean.z[i]);
        break;
      case 1:
        dirty.push(clean.x[i], b, clean.z[i]);
        break;
      case 2:
        dirty.push(clean.x[i], clean.y[i], b);
        break;
      default:
        dirty.push(b, b, b);
        break;
    }
  }
  return dirty;
}

TEST(VoteKernels, NonFinitePointsCastNoVote) {
  const std::uint32_t seed = 31;
  const float inf = std::numeric_limits<float>::infinity();
  const Soa clean = toSoa(synthetic::randomCloud(500, seed, 2.f));
  const Soa dirty = spoil(clean, {std::numeric_limits<float>::quiet_NaN(), inf, -inf}, seed);
  for (double res : {45.0, 9.0}) {
    const HoughSpaceSettings p = atResolution(res);
    const auto want = expectAllKernelsMatch(p, dirty, describe("nan/inf", seed, res, dirty.size()));
    EXPECT_TRUE(sameCounts(want, countsWith(VoteKernel::Reference, p, clean)))
        << "a NaN or inf point voted, seed " << seed << ", " << res << " deg";
  }
}

TEST(VoteKernels, AbsurdAndTinyCoordinates) {
  // Finite but absurd values (a 0 normal component can still make them vote), points 100 m away and
  // subnormals: whatever the reference does with them, every kernel must do the same.
  const std::uint32_t seed = 32;
  const Soa clean = toSoa(synthetic::randomCloud(500, seed, 2.f));
  Soa dirty = spoil(clean, {3e38f, -3e38f, 1e30f, -1e30f, 1e20f, -1e20f, 1e-40f, -1e-41f}, seed);
  for (int i = 0; i < 40; ++i) {
    dirty.push(100.f + i, -100.f, 50.f);
    dirty.push(1e-40f * i, -1e-41f, 1e-42f);
    dirty.push(0.f, 0.f, -0.f);
  }
  for (double res : {45.0, 9.0}) {
    expectAllKernelsMatch(atResolution(res), dirty, describe("absurd", seed, res, dirty.size()));
  }
}

TEST(VoteKernels, ExactBinEdges) {
  // With x = y = 0 every pair sees d = nz * z, and the floor pair (0, 0) has nz == 1 exactly.
  // A bin width of 0.125 m is exact in binary, so z = d_min + k * 0.125 lands exactly on edge k.
  for (double res_d : {0.125, 0.1}) {
    HoughSpaceSettings p = atResolution(9.0);
    p.d_resolution = res_d;
    PlaneHoughSpace shape(p);
    const int nbins = shape.numDistanceBins();
    Soa edges;
    for (int k = -2; k <= nbins + 1; ++k) {
      const float z = static_cast<float>(p.d_min + k * res_d);
      edges.push(0.f, 0.f, z);
      edges.push(0.f, 0.f, std::nextafter(z, -1e9f));
      edges.push(0.f, 0.f, std::nextafter(z, 1e9f));
      edges.push(0.3f, -0.2f, z);  // tilted pairs see other values near edges
    }
    const auto want = expectAllKernelsMatch(p, edges, describe("edges", 0, 9.0, edges.size()));
    if (res_d == 0.125) {
      // Independent of the reference: on the floor pair z_k (u == k exactly) and its upper
      // neighbour both fall in bin k, whatever the rounding of the neighbours below.
      const int ix = shape.rhoXIndex(0.0), iy = shape.rhoYIndex(0.0);
      for (int k = 0; k < nbins; ++k) {
        EXPECT_GE(want[shape.anglePairIndex(ix, iy) * nbins + k], 2u) << "floor pair, edge " << k;
      }
      // z = d_min - ulp and z = d_max are outside [d_min, d_max): a lone point there votes nothing.
      Soa outside;
      outside.push(0.f, 0.f, std::nextafter(static_cast<float>(p.d_min), -1e9f));
      outside.push(0.f, 0.f, static_cast<float>(p.d_max));
      PlaneHoughSpace space(p);
      for (VoteKernel k : kFastKernels) {
        if (!voteKernelSupported(k)) continue;
        space.reset();
        space.vote(outside.x.data(), outside.y.data(), outside.z.data(), outside.size(), k);
        EXPECT_EQ(space.count({ix, iy, 0}) + space.count({ix, iy, nbins - 1}), 0u) << toString(k);
      }
    }
  }
}

TEST(VoteKernels, PointCountsAroundBlockSizes) {
  const std::uint32_t seed = 41;
  const Soa pool = toSoa(synthetic::randomCloud(1100, seed, 2.f));
  for (std::size_t n :
       {0u, 1u, 7u, 8u, 9u, 15u, 16u, 17u, 63u, 64u, 65u, 127u, 128u, 129u, 1000u + 7u}) {
    Soa cloud;
    for (std::size_t i = 0; i < n; ++i) cloud.push(pool.x[i], pool.y[i], pool.z[i]);
    const auto want =
        expectAllKernelsMatch(atResolution(15.0), cloud, describe("prefix", seed, 15.0, n));
    if (n == 0) {
      EXPECT_EQ(sum(want), 0u);
    }
  }
}

TEST(VoteKernels, CountsBeyondOneTileDoNotOverflow) {
  // 40,000 points on the floor: one cell gets more votes than a 15-bit tile counter holds, and the
  // cloud spans two tiles with a tail. The expected count is known without the reference.
  Soa floor;
  std::mt19937 rng(51);
  std::uniform_real_distribution<float> u(-1.f, 1.f);
  for (int i = 0; i < 40000; ++i) floor.push(1.f + u(rng), u(rng), -0.45f);
  const HoughSpaceSettings p = atResolution(45.0);
  const auto want = expectAllKernelsMatch(p, floor, "40000 floor points, seed 51");
  PlaneHoughSpace shape(p);
  const HoughBin floor_bin{shape.rhoXIndex(0.0), shape.rhoYIndex(0.0), shape.distanceBin(-0.45f)};
  EXPECT_EQ(want[shape.linearIndex(floor_bin)], 40000u);
}

TEST(VoteKernels, MoreThan32DistanceBins) {
  const std::uint32_t seed = 61;
  const Soa cloud = toSoa(synthetic::randomCloud(1000 + 7, seed, 3.f));
  struct Range {
    double lo, hi, res;
  };
  // 120 bins (4 passes, the last partial), 33, 64 (exactly two passes), 32, 31 and a single bin.
  for (const Range r : {Range{-3.0, 3.0, 0.05}, Range{-1.0, 2.3, 0.1}, Range{-3.2, 3.2, 0.1},
                        Range{-1.6, 1.6, 0.1}, Range{-1.0, 2.1, 0.1}, Range{-0.5, 0.5, 1.0}}) {
    HoughSpaceSettings p = atResolution(9.0);
    p.d_min = r.lo;
    p.d_max = r.hi;
    p.d_resolution = r.res;
    const int nbins = PlaneHoughSpace(p).numDistanceBins();
    const auto want = expectAllKernelsMatch(
        p, cloud, describe(("d bins " + std::to_string(nbins)).c_str(), seed, 9.0, cloud.size()));
    EXPECT_GT(sum(want), 0u) << nbins << " bins";
  }
}

TEST(VoteKernels, AnyNumberOfAnglePairs) {
  const std::uint32_t seed = 71;
  const Soa cloud = toSoa(synthetic::randomCloud(300, seed, 2.f));
  // rho_x fixed at 0 and rho_y over k samples: 1, 3, 7, 8, 9, 15, 16, 17, 31, 33 pairs (the SIMD
  // kernels pad to 16 lanes with NaN normals that must cast no vote and never be written).
  for (int pairs : {1, 3, 7, 8, 9, 15, 16, 17, 31, 33}) {
    HoughSpaceSettings p;
    p.angular_resolution = deg2rad(2.0);
    p.rho_x_min = p.rho_x_max = 0.0;
    p.rho_y_min = deg2rad(-2.0 * (pairs / 2));
    p.rho_y_max = deg2rad(2.0 * (pairs - 1 - pairs / 2));
    ASSERT_EQ(PlaneHoughSpace(p).numAnglePairs(), static_cast<std::size_t>(pairs));
    expectAllKernelsMatch(
        p, cloud, describe(("pairs " + std::to_string(pairs)).c_str(), seed, 2.0, cloud.size()));
  }
}

TEST(VoteKernels, VotesAddUpOverCalls) {
  // vote() adds to the counts until reset(): two halves must equal the whole, for every kernel.
  const std::uint32_t seed = 81;
  const Soa cloud = toSoa(synthetic::randomCloud(777, seed, 2.f));
  const HoughSpaceSettings p = atResolution(9.0);
  const auto whole = countsWith(VoteKernel::Reference, p, cloud);
  for (VoteKernel k : kFastKernels) {
    if (!voteKernelSupported(k)) continue;
    PlaneHoughSpace space(p);
    space.vote(cloud.x.data(), cloud.y.data(), cloud.z.data(), 300, k);
    space.vote(cloud.x.data() + 300, cloud.y.data() + 300, cloud.z.data() + 300, cloud.size() - 300,
               k);
    EXPECT_TRUE(sameCounts(space.counts(), whole)) << toString(k) << ", seed " << seed;
  }
}

/// \brief n counters ending exactly where an inaccessible page begins: any access past the end of
/// the accumulator, even one that adds zero, crashes the test instead of passing unseen.
class GuardedCounts {
 public:
  explicit GuardedCounts(std::size_t n) : n_(n) {
    const std::size_t page = static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
    const std::size_t bytes = n * sizeof(std::uint32_t);
    data_pages_ = (bytes + page - 1) / page;
    size_ = (data_pages_ + 1) * page;
    void* m = mmap(nullptr, size_, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (m == MAP_FAILED) return;
    base_ = static_cast<char*>(m);
    mprotect(base_ + data_pages_ * page, page, PROT_NONE);
    counts_ = reinterpret_cast<std::uint32_t*>(base_ + data_pages_ * page - bytes);
    std::fill(counts_, counts_ + n_, 0u);
  }
  ~GuardedCounts() {
    if (base_) munmap(base_, size_);
  }
  GuardedCounts(const GuardedCounts&) = delete;
  GuardedCounts& operator=(const GuardedCounts&) = delete;
  std::uint32_t* data() { return counts_; }
  std::vector<std::uint32_t> copy() const { return {counts_, counts_ + n_}; }

 private:
  std::size_t n_ = 0, data_pages_ = 0, size_ = 0;
  char* base_ = nullptr;
  std::uint32_t* counts_ = nullptr;
};

TEST(VoteKernels, NeverTouchMemoryPastTheAccumulator) {
  // Padded lanes (NaN normals) and the bits above the last distance bin must never reach memory.
  const std::uint32_t seed = 91;
  const Soa cloud = toSoa(synthetic::randomCloud(200, seed, 2.f));
  const VotePoints pts{cloud.x.data(), cloud.y.data(), cloud.z.data(), cloud.size()};
  for (int pairs : {1, 7, 17}) {
    for (double d_max : {2.0, 2.3}) {  // 30 and 33 distance bins
      HoughSpaceSettings p;
      p.angular_resolution = deg2rad(5.0);
      p.rho_x_min = p.rho_x_max = 0.0;
      p.rho_y_min = 0.0;
      p.rho_y_max = deg2rad(5.0 * (pairs - 1));
      p.d_max = d_max;
      const PlaneHoughSpace space(p);
      const auto want = countsWith(VoteKernel::Reference, p, cloud);
      for (VoteKernel k : kFastKernels) {
        if (!voteKernelSupported(k)) continue;
        GuardedCounts counts(space.numBins());
        ASSERT_NE(counts.data(), nullptr) << "mmap failed";
        detail::vote(k, space.geometry(), pts, counts.data());
        EXPECT_TRUE(sameCounts(counts.copy(), want))
            << toString(k) << ", " << pairs << " pairs, " << space.numDistanceBins()
            << " bins, seed " << seed;
      }
    }
  }
}
