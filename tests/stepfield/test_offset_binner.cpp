#include <pcl_terrain/stepfield/grid_radon_transform.h>
#include <pcl_terrain/stepfield/offset_binner.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

using namespace pcl_terrain;

namespace {

// Values the fast bins find hardest: whole multiples of the step and the cell, and a few ulps
// either side, positive and negative, far from and near the origin.
std::vector<double> borderValues(double cell, double step) {
  std::vector<double> v;
  for (int k = -2000; k <= 2000; ++k)
    for (double base : {k * step, k * cell, k * step - 1e-9 * step, (k + 0.5) * step}) {
      double x = base;
      for (int u = 0; u < 4; ++u) x = std::nextafter(x, -1e300);
      for (int u = 0; u < 9; ++u, x = std::nextafter(x, 1e300)) {
        v.push_back(x);
        v.push_back(static_cast<float>(x));  // the transform's coordinates are floats
      }
    }
  return v;
}

void expectSameAsReference(double cell, double step, int bins) {
  OffsetBinner b(cell, step, bins);
  std::vector<double> values = borderValues(cell, step);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-40.0, 40.0);
  for (int k = 0; k < 200000; ++k) values.push_back(u(rng));
  ASSERT_TRUE(b.setBound(40.0 + 2000 * cell));
  std::size_t declined = 0;
  for (double v : values) {
    ASSERT_EQ(b.bin(v), b.exactBin(v)) << "v = " << v;
    const int fast = b.fastBin(v);
    if (fast >= 0) {
      ASSERT_EQ(fast, b.exactBin(v)) << "v = " << v;
    }
    declined += fast < 0;
  }
  // The random values are declined only within about 1e-11 of a border.
  EXPECT_LT(declined, values.size() / 2);
}

}  // namespace

TEST(OffsetBinner, FastBinsEqualTheFmodReference) {
  expectSameAsReference(0.09, 0.006, 15);
  expectSameAsReference(0.1, 0.005, 20);
  // A cell that is a whole multiple only within the transform's 1e-6 tolerance.
  expectSameAsReference(0.09 * (1 + 5e-7), 0.006, 15);
  expectSameAsReference(0.09, 0.09, 1);
}

TEST(OffsetBinner, NoFastBinsForUnboundedCoordinates) {
  OffsetBinner b(0.09, 0.006, 15);
  EXPECT_FALSE(b.setBound(std::numeric_limits<double>::infinity()));
  EXPECT_FALSE(b.setBound(std::numeric_limits<double>::quiet_NaN()));
  EXPECT_FALSE(b.setBound(1e9));
  EXPECT_EQ(b.bin(1e9 + 0.05), b.exactBin(1e9 + 0.05));
  EXPECT_TRUE(b.setBound(100.0));
}

TEST(GridRadonTransform, VotesEqualTheWrappedAndBinnedReference) {
  // Lattice points (as the segmenter gives), random points, points with negative and large
  // coordinates: every row and column count as wrapped() + bin() per point and angle give it.
  std::vector<Eigen::Vector2f> pts;
  for (int iy = 0; iy < 60; ++iy)
    for (int ix = 0; ix < 60; ++ix) pts.emplace_back((ix + 0.5f) * 0.006f, (iy + 0.5f) * 0.006f);
  for (int ix = 0; ix < 200; ++ix) pts.emplace_back(ix * 0.006f, -ix * 0.09f);
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(-30.f, 30.f);
  for (int k = 0; k < 2000; ++k) pts.emplace_back(u(rng), u(rng));
  for (double cell : {0.09, 0.1}) {
    GridRadonTransform t(cell, cell / 15, M_PI / 180.0);
    t.compute(pts);
    for (int it = 0; it < t.numTheta(); ++it) {
      std::vector<std::uint32_t> rows(t.numOffsets(), 0), cols(t.numOffsets(), 0);
      for (const Eigen::Vector2f& p : pts) {
        const Eigen::Vector2d w = t.wrapped(p, it);
        ++rows[t.bin(w.x())];
        ++cols[t.bin(w.y())];
      }
      for (int k = 0; k < t.numOffsets(); ++k) {
        ASSERT_EQ(t.rowVotes(it, k), rows[k]) << "cell " << cell << " theta " << it << " bin " << k;
        ASSERT_EQ(t.columnVotes(it, k), cols[k])
            << "cell " << cell << " theta " << it << " bin " << k;
      }
    }
  }
}

TEST(GridRadonTransform, BinsEqualWrappedAndBinnedAlsoBeyondTheVotedPoints) {
  GridRadonTransform t;
  t.compute({{0.1f, 0.2f}, {0.5f, 0.3f}});  // fast bins valid up to |x|, |y| of about 0.8 m
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-500.f, 500.f);
  for (int k = 0; k < 20000; ++k) {
    const Eigen::Vector2f p(u(rng), u(rng));
    const int it = k % t.numTheta();
    const Eigen::Vector2d w = t.wrapped(p, it);
    ASSERT_EQ(t.bins(p, it), Eigen::Vector2i(t.bin(w.x()), t.bin(w.y())));
  }
}
