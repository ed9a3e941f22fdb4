// Histogram distances, and the FLANN histogram-intersection ordering trap (flann-lib/flann#212).
#include <pcl_terrain/texton/histogram_distance.h>

#include <flann/flann.hpp>
#include <gtest/gtest.h>

#include <random>

using namespace pcl_terrain::texton;

namespace {

std::vector<float> randomHistogram(std::mt19937& rng, int bins) {
  std::gamma_distribution<float> g(0.5f, 1.0f);
  std::vector<float> h(bins);
  float s = 0;
  for (auto& v : h) s += v = g(rng);
  for (auto& v : h) v /= s;
  return h;
}

}  // namespace

TEST(HistogramDistance, KnownValues) {
  const std::vector<float> a = {0.5f, 0.5f, 0.0f}, b = {0.0f, 0.5f, 0.5f};
  EXPECT_NEAR(histogramDistance(a, b, DistanceType::Euclidean), std::sqrt(0.5), 1e-6);
  EXPECT_NEAR(histogramDistance(a, b, DistanceType::Intersection), 0.5, 1e-6);
  EXPECT_NEAR(histogramDistance(a, b, DistanceType::ChiSquared), 0.5,
              1e-6);  // 0.5 * (0.25/0.5 * 2)
  for (DistanceType t :
       {DistanceType::Euclidean, DistanceType::Intersection, DistanceType::ChiSquared})
    EXPECT_NEAR(histogramDistance(a, a, t), 0.0, 1e-7);
}

// The trap: FLANN's HistIntersectionDistance is the similarity sum(min), so FLANN's "nearest"
// neighbour under it is the least similar histogram. For L1-normalised histograms
// 1 - HI = 0.5 |a - b|_1, so FLANN's L1 ranks exactly as our Intersection distance does.
TEST(HistogramDistance, FlannHistIntersectionSortsTheWrongWayL1DoesNot) {
  const std::uint32_t seed = 21;
  std::mt19937 rng(seed);
  const int bins = 16, n = 40;
  std::vector<float> data;
  std::vector<std::vector<float>> hs;
  for (int i = 0; i < n; ++i) {
    hs.push_back(randomHistogram(rng, bins));
    data.insert(data.end(), hs.back().begin(), hs.back().end());
  }
  std::vector<float> q = randomHistogram(rng, bins);
  int best = -1, worst = -1;
  double bd = 1e9, wd = -1;
  for (int i = 0; i < n; ++i) {
    const double d = histogramDistance(q, hs[i], DistanceType::Intersection);
    if (d < bd) {
      bd = d;
      best = i;
    }
    if (d > wd) {
      wd = d;
      worst = i;
    }
  }
  flann::Matrix<float> dataset(data.data(), n, bins), query(q.data(), 1, bins);
  int idx = -1;
  float dist = 0;
  flann::Matrix<int> mi(&idx, 1, 1);
  flann::Matrix<float> md(&dist, 1, 1);

  flann::Index<flann::HistIntersectionDistance<float>> hi(dataset, flann::LinearIndexParams());
  hi.buildIndex();
  hi.knnSearch(query, mi, md, 1, flann::SearchParams());
  EXPECT_EQ(idx, worst) << "FLANN fixed its HistIntersectionDistance ordering? seed " << seed;
  EXPECT_NE(idx, best);

  flann::Index<flann::L1<float>> l1(dataset, flann::LinearIndexParams());
  l1.buildIndex();
  l1.knnSearch(query, mi, md, 1, flann::SearchParams());
  EXPECT_EQ(idx, best) << "seed " << seed;
  EXPECT_NEAR(0.5 * dist, bd, 1e-5);
}

TEST(HistogramDistance, ChiSquaredIsHalfOfFlanns) {
  std::mt19937 rng(4);
  auto a = randomHistogram(rng, 10), b = randomHistogram(rng, 10);
  flann::ChiSquareDistance<float> chi;
  EXPECT_NEAR(histogramDistance(a, b, DistanceType::ChiSquared), 0.5 * chi(a.data(), b.data(), 10),
              1e-5);
}
