// k-means: determinism for a seed, correct centres on separated clusters, exact k.
#include <pcl_terrain/texton/kmeans.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

using namespace pcl_terrain::texton;

namespace {

std::vector<float> clusters(std::uint32_t seed, int per_cluster) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> n(0.0f, 0.1f);
  const float centres[4][2] = {{0, 0}, {5, 0}, {0, 5}, {5, 5}};
  std::vector<float> d;
  for (int i = 0; i < per_cluster; ++i)
    for (const auto& c : centres) {
      d.push_back(c[0] + n(rng));
      d.push_back(c[1] + n(rng));
    }
  return d;
}

}  // namespace

TEST(KMeans, SameSeedSameCentres) {
  const auto data = clusters(3, 200);
  KMeansSettings p;
  p.k = 6;
  p.seed = 42;
  const auto a = kmeans(data, 2, p), b = kmeans(data, 2, p);
  ASSERT_EQ(a.size(), 12u);
  EXPECT_EQ(a, b);  // bit-identical
}

TEST(KMeans, FindsSeparatedClusters) {
  const auto data = clusters(5, 100);
  KMeansSettings p;
  p.k = 4;
  p.seed = 1;
  const auto c = kmeans(data, 2, p);
  ASSERT_EQ(c.size(), 8u);
  const float truth[4][2] = {{0, 0}, {5, 0}, {0, 5}, {5, 5}};
  for (const auto& t : truth) {
    float d2 = 0.0f;
    nearestCentre(t, c, 2, &d2);
    EXPECT_LT(d2, 0.05f * 0.05f) << "centre near (" << t[0] << ", " << t[1] << ") missing";
  }
}

TEST(KMeans, FewerDistinctPointsThanK) {
  const std::vector<float> data = {1, 1, 1, 1, 2, 2};
  KMeansSettings p;
  p.k = 5;
  const auto c = kmeans(data, 2, p);
  EXPECT_EQ(c.size(), 4u);  // only two distinct points: two centres
}

TEST(KMeans, IterationCapIsHonoured) {
  const auto data = clusters(9, 50);
  KMeansSettings p;
  p.k = 4;
  p.max_iterations = 1;
  EXPECT_EQ(kmeans(data, 2, p).size(), 8u);
}
