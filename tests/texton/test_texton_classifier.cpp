// Recognition of synthetic textures (single view and two views) with fixed seeds.
#include <pcl_terrain/texton/texton_classifier.h>

#include "synthetic_textures.h"

#include <gtest/gtest.h>

#include <cstdio>

using namespace pcl_terrain::texton;

namespace {

constexpr int kSize = 48;  // small images keep the suite fast
constexpr int kTrainPerClass = 3;
constexpr int kTestPerClass = 10;

std::vector<TextonSample> makeSamples(int first_seed, int per_class, int views = 1) {
  std::vector<TextonSample> out;
  const auto classes = test::textureClasses();
  for (std::size_t c = 0; c < classes.size(); ++c)
    for (int i = 0; i < per_class; ++i) {
      TextonSample s;
      s.label = classes[c].name;
      for (int v = 0; v < views; ++v)
        s.views.push_back(
            classes[c].make(kSize, static_cast<std::uint32_t>(first_seed + 1000 * c + 10 * i + v)));
      out.push_back(std::move(s));
    }
  return out;
}

// Prints the measured rate so that the documented numbers come from a test run.
double recognitionRate(const TextonClassifier& clf, const std::vector<TextonSample>& test) {
  int ok = 0;
  for (const auto& s : test) {
    const TextonResult r = clf.classify(s.views);
    ok += r.status == pcl_terrain::Status::Ok && r.label == s.label;
  }
  const double rate = static_cast<double>(ok) / test.size();
  std::printf("[ rate     ] %s %s: %d / %zu = %.2f %%\n",
              ::testing::UnitTest::GetInstance()->current_test_info()->name(),
              toString(clf.settings().distance), ok, test.size(), 100.0 * rate);
  return rate;
}

// Issue 7's gray 1-NN pipeline with a smaller dictionary and sample so that the suite stays fast.
TextonSettings smallParams() {
  TextonSettings p = TextonSettings::grayHistogram();
  p.samples_per_image = 300;
  p.textons_per_class = 6;
  p.kmeans_iterations = 15;
  p.seed = 3;
  return p;
}

}  // namespace

TEST(TextonClassifier, SyntheticSingleViewDefaultPipelineAtLeast98Percent) {
  TextonClassifier clf(smallParams());
  ASSERT_TRUE(clf.train(makeSamples(1, kTrainPerClass)));
  EXPECT_EQ(clf.dictionary().size(), 8 * 6);
  const auto test = makeSamples(500000, kTestPerClass);
  for (DistanceType d :
       {DistanceType::ChiSquared, DistanceType::Intersection, DistanceType::Euclidean}) {
    clf.setDistance(d);
    EXPECT_GE(recognitionRate(clf, test), 0.98)
        << toString(d) << ", train seeds from 1, test seeds from 500000";
  }
}

// The thesis's recipe (no contrast normalisation, soft bins, one shared dictionary) measured
// 91.25 % here when written (2026-12-13): it is kept as a preset, not as the default. The bound
// guards against regressions without pretending it reaches the default's 98 %.
TEST(TextonClassifier, SyntheticSingleViewSharedDictionaryAtLeast98Percent) {
  TextonSettings p = smallParams();
  p.textons_per_class = 0;  // the default's one shared dictionary of 100 textons
  p.textons = 100;
  TextonClassifier clf(p);
  ASSERT_TRUE(clf.train(makeSamples(1, kTrainPerClass)));
  EXPECT_GE(recognitionRate(clf, makeSamples(500000, kTestPerClass)), 0.98);
}

TEST(TextonClassifier, SyntheticSeedRecipeSoftBinsSharedDictionary) {
  TextonSettings p = TextonSettings::seedRecipe();
  p.downsample = 1.0;  // the synthetic images are already small
  p.samples_per_image = 300;
  p.textons = 32;
  p.kmeans_iterations = 15;
  TextonClassifier clf(p);
  ASSERT_TRUE(clf.train(makeSamples(1, kTrainPerClass)));
  EXPECT_GE(recognitionRate(clf, makeSamples(500000, kTestPerClass)), 0.85);
}

TEST(TextonClassifier, SyntheticTwoViewsAverageFusion) {
  TextonSettings p = smallParams();
  p.fusion = Fusion::Average;
  TextonClassifier clf(p);
  ASSERT_TRUE(clf.train(makeSamples(1, kTrainPerClass, 2)));
  EXPECT_GE(recognitionRate(clf, makeSamples(700000, 5, 2)), 0.98);
}

TEST(TextonClassifier, ResultHasBestAndSecondClass) {
  TextonClassifier clf(smallParams());
  ASSERT_TRUE(clf.train(makeSamples(1, 2)));
  const auto s = makeSamples(900000, 1);
  const TextonResult r = clf.classify(s[0].views);
  ASSERT_EQ(r.status, pcl_terrain::Status::Ok);
  EXPECT_NE(r.second_label, r.label);
  EXPECT_FALSE(r.second_label.empty());
  EXPECT_LE(r.best_distance, r.second_distance);
}

TEST(TextonClassifier, BadTrainingInputFailsCleanly) {
  TextonClassifier clf(smallParams());
  EXPECT_FALSE(clf.train({}));
  EXPECT_FALSE(clf.train({TextonSample{"grass", {GrayImage()}}}));
  EXPECT_FALSE(clf.trained());
  EXPECT_EQ(clf.classify({GrayImage(20, 20)}).status, pcl_terrain::Status::InsufficientData);
  TextonSettings bad;
  bad.downsample = 0.0;
  EXPECT_THROW(TextonClassifier{bad}, std::invalid_argument);
  TextonSettings vlad_nn;  // VLAD residuals have no histogram distance
  vlad_nn.classifier = ClassifierType::NearestNeighbour;
  EXPECT_THROW(TextonClassifier{vlad_nn}, std::invalid_argument);
}
