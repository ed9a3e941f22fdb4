// detail::levelRecords (the classifier's levelling of clouds without indices) against the plain
// loop it replaced: bit-identical coordinates and the std::isfinite count, for every record
// stride of PCL's xyz point types, lengths that are not a multiple of four, and NaN and infinite
// coordinates in every position.
#include <pcl_terrain/hough/level_kernel.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

using namespace pcl_terrain;

TEST(LevelKernel, IdenticalToThePlainLoop) {
  constexpr std::uint32_t kSeed = 28;
  std::mt19937 rng(kSeed);
  std::uniform_real_distribution<float> coord(-8.0f, 8.0f);
  std::uniform_int_distribution<int> special(0, 19);
  const float a[9] = {0.866f, 0.0f, 0.5f, 0.0f, 1.0f, 0.0f, -0.5f, 0.0f, 0.866f};
  const float b[3] = {0.1f, -0.2f, -0.5f};
  const float kNaN = std::numeric_limits<float>::quiet_NaN();
  const float kInf = std::numeric_limits<float>::infinity();
  for (const std::size_t stride : {4, 8, 12}) {
    for (const std::size_t n : {0, 1, 3, 4, 7, 1001}) {
      std::vector<float> records(n * stride + 1);
      for (float& v : records) {
        const int s = special(rng);
        v = s == 0 ? kNaN : s == 1 ? kInf : s == 2 ? -kInf : coord(rng);
      }
      std::vector<float> x(n), y(n), z(n);
      const std::size_t finite =
          detail::levelRecords(records.data(), stride, n, a, b, x.data(), y.data(), z.data());
      std::size_t expected_finite = 0;
      for (std::size_t i = 0; i < n; ++i) {
        const float* p = &records[i * stride];
        const float ex = a[0] * p[0] + a[1] * p[1] + a[2] * p[2] + b[0];
        const float ey = a[3] * p[0] + a[4] * p[1] + a[5] * p[2] + b[1];
        const float ez = a[6] * p[0] + a[7] * p[1] + a[8] * p[2] + b[2];
        EXPECT_EQ(std::memcmp(&ex, &x[i], sizeof ex), 0) << "x " << i << ", seed " << kSeed;
        EXPECT_EQ(std::memcmp(&ey, &y[i], sizeof ey), 0) << "y " << i << ", seed " << kSeed;
        EXPECT_EQ(std::memcmp(&ez, &z[i], sizeof ez), 0) << "z " << i << ", seed " << kSeed;
        expected_finite += std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]);
      }
      EXPECT_EQ(finite, expected_finite) << "stride " << stride << ", n " << n;
    }
  }
}
