// The default pipeline (colour textons, VLAD, SVM) on synthetic colour textures, tile voting,
// and the photo-disjoint split the tool evaluates with.
#include <pcl_terrain/texton/confusion_matrix.h>
#include <pcl_terrain/texton/dataset.h>
#include <pcl_terrain/texton/texton_classifier.h>

#include "synthetic_textures.h"

#include <gtest/gtest.h>

#include <map>
#include <set>

using namespace pcl_terrain::texton;

namespace {

// Four classes: two textures (white noise, blobs r = 5) x two tints. The gray pipeline can only
// tell the textures apart; colour textons also tell the tints apart.
struct ColourClass {
  const char* name;
  int texture;  // index into test::textureClasses()
  float rgb[3];
};
const ColourClass kClasses[4] = {{"grass_noise", 6, {0.3f, 0.8f, 0.2f}},
                                 {"earth_noise", 6, {0.7f, 0.45f, 0.2f}},
                                 {"grass_blobs", 5, {0.3f, 0.8f, 0.2f}},
                                 {"earth_blobs", 5, {0.7f, 0.45f, 0.2f}}};

std::vector<TextonSample> samples(std::uint32_t first_seed, int per_class, int size = 48) {
  const auto tex = test::textureClasses();
  std::vector<TextonSample> out;
  for (int c = 0; c < 4; ++c)
    for (int i = 0; i < per_class; ++i)
      out.push_back({kClasses[c].name,
                     {test::tint(tex[kClasses[c].texture].make(size, first_seed + 100 * c + i),
                                 kClasses[c].rgb)}});
  return out;
}

TextonSettings small(TextonSettings p) {
  p.textons = 16;
  p.colour_textons = 8;
  p.samples_per_image = 300;
  p.kmeans_iterations = 10;
  return p;
}

double rate(const TextonClassifier& clf, const std::vector<TextonSample>& test) {
  int ok = 0;
  for (const auto& s : test) ok += clf.classify(s.views).label == s.label;
  const double r = static_cast<double>(ok) / test.size();
  std::printf("[ rate     ] %s: %d / %zu = %.2f %%\n",
              ::testing::UnitTest::GetInstance()->current_test_info()->name(), ok, test.size(),
              100.0 * r);
  return r;
}

}  // namespace

TEST(ColourTextons, DefaultPipelineTellsTintsApartGrayCannot) {
  const auto train = samples(1, 4), test = samples(50000, 8);
  TextonClassifier colour(small(TextonSettings()));
  ASSERT_TRUE(colour.train(train));
  EXPECT_EQ(colour.classifier().classes().size(), 4u);
  EXPECT_GE(rate(colour, test), 0.96) << "train seeds from 1, test seeds from 50000";
  // Gray: the two tints of a texture differ only in brightness, which contrast normalisation
  // removes, so at most the texture is right: about half.
  TextonClassifier gray(small(TextonSettings::grayHistogram()));
  ASSERT_TRUE(gray.train(train));
  EXPECT_LE(rate(gray, test), 0.75);
}

TEST(ColourTextons, TileVoteOfPatchTrainedModel) {
  TextonSettings p = small(TextonSettings());
  p.patch = 24;
  p.patches_per_image = 4;
  TextonClassifier clf(p);
  ASSERT_TRUE(clf.train(samples(7, 3, 64)));
  EXPECT_GE(rate(clf, samples(60000, 6, 64)), 0.95)
      << "24 px patches, 64 px photos, 9 tiles per photo";
  EXPECT_EQ(tileGrid(64, 64, 24, 12).size(), 16u);  // x, y in {0, 12, 24, 36}
  EXPECT_EQ(tileGrid(20, 64, 24, 12).size(),
            4u);  // narrower than a tile: one column of 20 px tiles
}

TEST(ColourTextons, NearestClassMeanAndOtherSvmKernel) {
  const auto train = samples(3, 4), test = samples(70000, 6);
  TextonSettings ncm = small(TextonSettings());
  ncm.classifier = ClassifierType::NearestClassMean;
  ncm.vlad = false;
  TextonClassifier a(ncm);
  ASSERT_TRUE(a.train(train));
  EXPECT_GE(rate(a, test), 0.9);
  TextonSettings hi = small(TextonSettings());
  hi.svm_kernel = KernelType::Intersection;
  TextonClassifier b(hi);
  ASSERT_TRUE(b.train(train));
  EXPECT_GE(rate(b, test), 0.9);
}

TEST(RandomSplit, ClassBalancedDisjointAndSeeded) {
  std::vector<std::string> labels;
  for (int i = 0; i < 40; ++i)
    labels.push_back(i % 4 == 3 ? "gravel" : "grass");  // 30 grass, 10 gravel
  labels.push_back("sand");                             // one sample only
  const std::vector<bool> a = randomSplit(labels, 0, 1), b = randomSplit(labels, 0, 1),
                          c = randomSplit(labels, 0, 2);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  std::map<std::string, int> train, total;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    ++total[labels[i]];
    train[labels[i]] += a[i];
  }
  EXPECT_EQ(train["grass"], 15);
  EXPECT_EQ(train["gravel"], 5);
  EXPECT_EQ(train["sand"], 1);  // a class of one sample can only train
  const std::vector<bool> d = randomSplit(labels, 12, 3);
  int gravel_train = 0;
  for (std::size_t i = 0; i < labels.size(); ++i) gravel_train += labels[i] == "gravel" && d[i];
  EXPECT_EQ(gravel_train, 9);  // 12 asked, but every class keeps a test sample
}

TEST(RandomSplit, GroupedConfusionMatrixCountsWithinGroupErrorsAsRight) {
  ConfusionMatrix cm;
  cm.add("asphalt", "asphalt", 3);
  cm.add("asphalt", "concrete", 1);  // wrong class, right group (paved)
  cm.add("sett", "gravel", 2);       // wrong group
  cm.add("sett", "cobblestone");
  EXPECT_DOUBLE_EQ(cm.rate(), 3.0 / 7.0);
  const ConfusionMatrix g = cm.grouped({{"asphalt", "paved"},
                                        {"concrete", "paved"},
                                        {"sett", "rough"},
                                        {"cobblestone", "rough"},
                                        {"gravel", "unpaved"}});
  EXPECT_DOUBLE_EQ(g.rate(), 5.0 / 7.0);
  EXPECT_DOUBLE_EQ(g.classRate("rough"), 1.0 / 3.0);
  ConfusionMatrix pooled;
  pooled.add(cm);
  pooled.add(cm);
  EXPECT_EQ(pooled.total(), 14);
  EXPECT_EQ(pooled.count("sett", "gravel"), 4);
}
