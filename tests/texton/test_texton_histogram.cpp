// Eq. 5.2 soft bins and the histograms built from them.
#include <pcl_terrain/texton/texton_histogram.h>

#include <gtest/gtest.h>

#include <numeric>
#include <random>

using namespace pcl_terrain::texton;

TEST(SoftBins, WeightsOfEightNeighboursSumToOne) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(0.0f, 3.0f);
  for (int trial = 0; trial < 100; ++trial) {
    float d[8], w[8];
    for (auto& v : d) v = u(rng);
    std::sort(d, d + 8);
    softBinWeights(d, 8, w);
    EXPECT_NEAR(std::accumulate(w, w + 8, 0.0), 1.0, 1e-6) << "trial " << trial << " seed 5";
    for (int i = 1; i < 8; ++i) EXPECT_GE(w[i - 1], w[i]);  // nearer textons weigh more
  }
}

TEST(SoftBins, MatchesEquation52) {
  const float d[3] = {1.0f, 2.0f, 3.0f};
  float w[3];
  softBinWeights(d, 3, w);
  // raw 1 - d/6 = 5/6, 4/6, 3/6 (sum 2 = k - 1), normalised by 2.
  EXPECT_NEAR(w[0], 5.0 / 12.0, 1e-6);
  EXPECT_NEAR(w[1], 4.0 / 12.0, 1e-6);
  EXPECT_NEAR(w[2], 3.0 / 12.0, 1e-6);
  const float zero[4] = {0, 0, 0, 0};
  float wz[4];
  softBinWeights(zero, 4, wz);
  for (float v : wz) EXPECT_FLOAT_EQ(v, 0.25f);
}

TEST(TextonHistogram, HardAndSoftAreNormalisedAndHardCountsNearest) {
  TextonDictionary dict;
  std::vector<float> centres;
  for (int i = 0; i < 10; ++i) centres.push_back(static_cast<float>(i));  // 1-D textons 0..9
  dict.setCentres(centres, 1);
  ResponseImage r;
  r.width = 4;
  r.height = 1;
  r.dims = 1;
  r.data = {0.1f, 0.2f, 4.9f, 9.0f};
  const auto hard = textonHistogram(dict, r, BinMode::Hard);
  ASSERT_EQ(hard.size(), 10u);
  EXPECT_FLOAT_EQ(hard[0], 0.5f);
  EXPECT_FLOAT_EQ(hard[5], 0.25f);
  EXPECT_FLOAT_EQ(hard[9], 0.25f);
  const auto soft = textonHistogram(dict, r, BinMode::Soft, 8);
  EXPECT_NEAR(std::accumulate(soft.begin(), soft.end(), 0.0), 1.0, 1e-6);
  EXPECT_GT(soft[1], 0.0f);  // neighbours get a share
  EXPECT_LT(soft[0], hard[0]);
}

TEST(TextonDictionary, NearestMatchesBruteForceAndCopiesRebuildIndex) {
  std::mt19937 rng(8);
  std::normal_distribution<float> n;
  std::vector<float> centres(50 * 8);
  for (auto& v : centres) v = n(rng);
  TextonDictionary a;
  a.setCentres(centres, 8);
  const TextonDictionary b = a;  // the copy must own its index
  ResponseImage r;
  r.width = 100;
  r.height = 1;
  r.dims = 8;
  r.data.resize(800);
  for (auto& v : r.data) v = n(rng);
  std::vector<int> idx;
  std::vector<float> d2;
  b.nearest(r, 3, idx, d2);
  ASSERT_EQ(idx.size(), 300u);
  for (int p = 0; p < 100; ++p) {
    std::vector<std::pair<float, int>> all;
    for (int c = 0; c < 50; ++c) {
      float s = 0;
      for (int d = 0; d < 8; ++d)
        s += (r.data[p * 8 + d] - centres[c * 8 + d]) * (r.data[p * 8 + d] - centres[c * 8 + d]);
      all.push_back({s, c});
    }
    std::sort(all.begin(), all.end());
    for (int j = 0; j < 3; ++j) {
      EXPECT_EQ(idx[p * 3 + j], all[j].second) << "pixel " << p << " seed 8";
      EXPECT_NEAR(d2[p * 3 + j], all[j].first, 1e-4);
    }
  }
}
