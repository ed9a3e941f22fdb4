// Uniform LBP (riu2) histograms and the LBP baseline classifier.
#include <pcl_terrain/texton/lbp.h>

#include "synthetic_textures.h"

#include <gtest/gtest.h>

#include <numeric>

using namespace pcl_terrain::texton;

TEST(Lbp, SizesNormalisationAndFlatImage) {
  const GrayImage flat(20, 20, 0.5f);
  const auto h = lbpHistogram(flat, {1, 2, 3});
  ASSERT_EQ(h.size(), 10u + 18u + 26u);  // P + 2 bins for P = 8, 16, 24
  EXPECT_NEAR(std::accumulate(h.begin(), h.end(), 0.0), 1.0, 1e-6);
  // A flat image: every neighbour >= centre, the all-ones uniform code P.
  EXPECT_NEAR(h[8], 1.0 / 3.0, 1e-6);
  EXPECT_NEAR(h[10 + 16], 1.0 / 3.0, 1e-6);
  EXPECT_TRUE(lbpHistogram(GrayImage(5, 5), {3}).empty());  // no pixel has its circle inside
}

TEST(Lbp, RadiusOneIsInvariantToQuarterTurn) {
  const GrayImage img = test::noise(40, 1.0, 3);
  const auto a = lbpHistogram(img, {1}), b = lbpHistogram(test::rotate90(img), {1});
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i], b[i], 1e-6) << "bin " << i;
}

TEST(Lbp, BaselineRecognisesSyntheticTextures) {
  const auto classes = test::textureClasses();
  std::vector<TextonSample> train, test;
  for (std::size_t c = 0; c < classes.size(); ++c) {
    for (int i = 0; i < 3; ++i)
      train.push_back(
          {classes[c].name, {classes[c].make(48, static_cast<std::uint32_t>(1 + 1000 * c + i))}});
    for (int i = 0; i < 5; ++i)
      test.push_back({classes[c].name,
                      {classes[c].make(48, static_cast<std::uint32_t>(500000 + 1000 * c + i))}});
  }
  LbpClassifier lbp;
  ASSERT_TRUE(lbp.train(train));
  int ok = 0;
  for (const auto& s : test) ok += lbp.classify(s.views).label == s.label;
  // riu2 is rotation invariant, so stripes that differ only in orientation (0 vs 60 deg, same
  // period) cannot be told apart: the bound allows exactly that confusion.
  EXPECT_GE(ok, static_cast<int>(test.size()) - 5) << ok << " / " << test.size();
}
