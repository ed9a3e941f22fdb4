// One-vs-rest linear SVMs: separable data is separated, training is deterministic, bad input
// refused.
#include <pcl_terrain/texton/linear_svm.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

using namespace pcl_terrain::texton;

namespace {

// Three Gaussian clouds (sd 0.3) around (0, 0), (3, 0), (0, 3); seed fixed.
void clouds(std::uint32_t seed, int per_class, std::vector<std::vector<float>>& x,
            std::vector<int>& y) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> n(0.0f, 0.3f);
  const float c[3][2] = {{0, 0}, {3, 0}, {0, 3}};
  for (int i = 0; i < per_class; ++i)
    for (int k = 0; k < 3; ++k) {
      x.push_back({c[k][0] + n(rng), c[k][1] + n(rng)});
      y.push_back(k);
    }
}

int argmax(const std::vector<double>& s) {
  return static_cast<int>(std::max_element(s.begin(), s.end()) - s.begin());
}

}  // namespace

TEST(LinearSvm, SeparatesThreeCloudsAndGeneralises) {
  std::vector<std::vector<float>> x, xt;
  std::vector<int> y, yt;
  clouds(1, 30, x, y);
  clouds(99, 50, xt, yt);
  LinearSvm svm;
  ASSERT_TRUE(svm.train(x, y, 3));
  EXPECT_EQ(svm.dims(), 2);
  int ok = 0;
  for (std::size_t i = 0; i < xt.size(); ++i) ok += argmax(svm.scores(xt[i])) == yt[i];
  EXPECT_EQ(ok, static_cast<int>(xt.size())) << "clouds 3 sd apart, seed 99";
  // The bias matters: the clouds are not centred on the origin.
  EXPECT_NE(svm.weights()[0].back(), 0.0f);
}

TEST(LinearSvm, SameSeedSameWeights) {
  std::vector<std::vector<float>> x;
  std::vector<int> y;
  clouds(5, 20, x, y);
  LinearSvm a, b;
  ASSERT_TRUE(a.train(x, y, 3));
  ASSERT_TRUE(b.train(x, y, 3));
  EXPECT_EQ(a.weights(), b.weights());
}

TEST(LinearSvm, RefusesBadInput) {
  LinearSvm svm;
  EXPECT_FALSE(svm.train({}, {}, 2));
  EXPECT_FALSE(svm.train({{1.0f}, {1.0f, 2.0f}}, {0, 1}, 2));  // ragged
  EXPECT_FALSE(svm.train({{1.0f}, {2.0f}}, {0, 2}, 2));        // label out of range
  EXPECT_FALSE(svm.train({{1.0f}, {2.0f}}, {0, 0}, 2));        // class 1 has no row
  EXPECT_TRUE(svm.scores({1.0f}).empty());
  LinearSvmSettings p;
  p.c = 0.0;
  try {
    p.validate();
    FAIL() << "c = 0 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("svm c"), std::string::npos);
  }
  EXPECT_THROW(svm.setWeights({{1.0f, 2.0f}, {1.0f}}), std::invalid_argument);
}
