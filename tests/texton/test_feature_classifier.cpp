// The classifier stage: 1-NN, nearest class mean and the kernel-mapped SVM on histograms.
#include <pcl_terrain/texton/feature_classifier.h>

#include <gtest/gtest.h>

#include <random>

using namespace pcl_terrain::texton;

namespace {

// Normalised 8-bin histograms whose mass sits around bin 2 * class + 1 (seeded noise).
std::vector<float> histogramOf(int cls, std::mt19937& rng) {
  std::uniform_real_distribution<float> u(0.0f, 0.3f);
  std::vector<float> h(8);
  for (auto& v : h) v = u(rng);
  h[2 * cls] += 0.6f;
  h[2 * cls + 1] += 1.0f;
  float s = 0.0f;
  for (float v : h) s += v;
  for (auto& v : h) v /= s;
  return h;
}

void data(std::uint32_t seed, int per_class, std::vector<std::vector<float>>& x,
          std::vector<std::string>& y) {
  std::mt19937 rng(seed);
  const char* names[4] = {"asphalt", "grass", "gravel", "sett"};
  for (int i = 0; i < per_class; ++i)
    for (int c = 0; c < 4; ++c) {
      x.push_back(histogramOf(c, rng));
      y.push_back(names[c]);
    }
}

double rate(const FeatureClassifier& f, const std::vector<std::vector<float>>& x,
            const std::vector<std::string>& y) {
  int ok = 0;
  for (std::size_t i = 0; i < x.size(); ++i) ok += f.classify(x[i]).label == y[i];
  return static_cast<double>(ok) / x.size();
}

}  // namespace

TEST(FeatureClassifier, EveryTypeRecognisesSeparatedHistograms) {
  std::vector<std::vector<float>> x, xt;
  std::vector<std::string> y, yt;
  data(1, 10, x, y);
  data(77, 25, xt, yt);
  for (ClassifierType t :
       {ClassifierType::NearestNeighbour, ClassifierType::NearestClassMean, ClassifierType::Svm}) {
    FeatureClassifierSettings s;
    s.type = t;
    FeatureClassifier f;
    ASSERT_TRUE(f.train(x, y, 8, s)) << toString(t);
    EXPECT_EQ(f.classes(), (std::vector<std::string>{"asphalt", "grass", "gravel", "sett"}));
    EXPECT_GE(rate(f, xt, yt), 0.99) << toString(t) << ", train seed 1, test seed 77";
    const TextonResult r = f.classify(xt[0]);
    EXPECT_LE(r.best_distance, r.second_distance);
    EXPECT_NE(r.label, r.second_label);
  }
}

TEST(FeatureClassifier, NearestNeighbourEqualsNearestClasses) {
  std::vector<std::vector<float>> x, xt;
  std::vector<std::string> y, yt;
  data(3, 4, x, y);
  data(4, 3, xt, yt);
  FeatureClassifierSettings s;
  s.type = ClassifierType::NearestNeighbour;
  s.distance = DistanceType::Intersection;
  FeatureClassifier f;
  ASSERT_TRUE(f.train(x, y, 8, s));
  for (const auto& h : xt) {
    const TextonResult a = f.classify(h), b = nearestClasses(h, x, y, DistanceType::Intersection);
    EXPECT_EQ(a.label, b.label);
    EXPECT_EQ(a.best_distance, b.best_distance);
    EXPECT_EQ(a.second_label, b.second_label);
  }
}

TEST(FeatureClassifier, NearestClassMeanStoresOneMeanPerClass) {
  FeatureClassifierSettings s;
  s.type = ClassifierType::NearestClassMean;
  s.distance = DistanceType::Euclidean;
  FeatureClassifier f;
  ASSERT_TRUE(f.train({{1, 0}, {0.5f, 0.5f}, {0, 1}}, {"a", "a", "b"}, 2, s));
  ASSERT_EQ(f.references().size(), 2u);
  EXPECT_FLOAT_EQ(f.references()[0][0], 0.75f);
  EXPECT_FLOAT_EQ(f.references()[0][1], 0.25f);
  EXPECT_EQ(f.classify({0.6f, 0.4f}).label, "a");
}

TEST(FeatureClassifier, SignedTailOnlyForTheSvmAndModelSizesChecked) {
  FeatureClassifierSettings nn;
  nn.type = ClassifierType::NearestNeighbour;
  FeatureClassifier f;
  EXPECT_FALSE(
      f.train({{0.5f, 0.5f, -0.2f}}, {"a"}, 2, nn));  // a VLAD tail has no histogram distance
  FeatureClassifierSettings svm;
  ASSERT_TRUE(f.train({{0.9f, 0.1f, -0.5f}, {0.1f, 0.9f, 0.5f}}, {"a", "b"}, 2, svm));
  EXPECT_EQ(f.embed({0.9f, 0.1f, -0.5f}).size(),
            2u * 5u + 1u);  // 5 map values per bin, the tail as is
  EXPECT_EQ(f.classify({0.8f, 0.2f, -0.4f}).label, "a");
  EXPECT_THROW(f.setModel(svm, 3, 2, {"a", "b"}, {}, {}, {{1.0f}}), std::invalid_argument);
  EXPECT_THROW(f.setModel(nn, 2, 2, {"b", "a"}, {{1, 0}}, {"a"}, {}),
               std::invalid_argument);  // unsorted classes
}
