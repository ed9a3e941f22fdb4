// Homogeneous kernel maps: dot products of mapped values approximate chi2 and intersection.
#include <pcl_terrain/texton/kernel_map.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

using namespace pcl_terrain::texton;

namespace {

double mappedDot(float x, float y, KernelType t) {
  std::vector<float> a, b;
  appendKernelMap(&x, 1, t, a);
  appendKernelMap(&y, 1, t, b);
  return std::inner_product(a.begin(), a.end(), b.begin(), 0.0);
}

}  // namespace

// Histogram bins range over about 1e-4 .. 1. The error comes from the spectrum's tail beyond
// n L and from aliasing at ratios beyond exp(2 pi / L) = 535 (there k itself is tiny against the
// larger bin). Measured over this grid, relative to max(x, y): chi2 1.52 %, intersection 23.6 %
// (2026-12-18); asserted at 2 % and 25 %.
TEST(KernelMap, ApproximatesChi2AndIntersection) {
  const std::vector<float> v{1e-4f, 1e-3f, 0.01f, 0.05f, 0.1f, 0.3f, 0.5f, 1.0f};
  double worst_chi2 = 0.0, worst_hi = 0.0;
  for (float x : v)
    for (float y : v) {
      const double scale = std::max(x, y);
      worst_chi2 = std::max(
          worst_chi2, std::fabs(mappedDot(x, y, KernelType::Chi2) - 2.0 * x * y / (x + y)) / scale);
      worst_hi = std::max(
          worst_hi, std::fabs(mappedDot(x, y, KernelType::Intersection) - std::min(x, y)) / scale);
    }
  std::printf("[ kmap     ] worst relative error chi2 %.4f, intersection %.4f\n", worst_chi2,
              worst_hi);
  EXPECT_LT(worst_chi2, 0.02);
  EXPECT_LT(worst_hi,
            0.25);  // the intersection kernel's spectrum decays slower: a coarse approximation
}

TEST(KernelMap, ZerosMapToZerosAndEachValueGivesFiveNumbers) {
  const float x[3] = {0.0f, 0.25f, -1.0f};
  std::vector<float> out;
  appendKernelMap(x, 3, KernelType::Chi2, out);
  ASSERT_EQ(out.size(), 15u);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(out[i], 0.0f);
  for (int i = 10; i < 15; ++i) EXPECT_EQ(out[i], 0.0f);
  EXPECT_NEAR(
      out[5] * out[5] + out[6] * out[6] + out[7] * out[7] + out[8] * out[8] + out[9] * out[9],
      0.25 * 0.985, 0.001);  // k(x, x) = x, times the map's 0.985
  EXPECT_EQ(pcl_terrain::fromStringOrThrow<KernelType>("intersection"), KernelType::Intersection);
  EXPECT_THROW(pcl_terrain::fromStringOrThrow<KernelType>("rbf"), std::invalid_argument);
}
