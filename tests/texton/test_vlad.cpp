// VLAD: residual sums per texton, signed square root, L2 normalisation.
#include <pcl_terrain/texton/vlad.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace pcl_terrain::texton;

TEST(Vlad, HandComputedResiduals) {
  TextonDictionary d;
  d.setCentres({0, 0, 10, 10}, 2);  // textons (0, 0) and (10, 10)
  ResponseImage r;
  r.width = 3;
  r.height = 1;
  r.dims = 2;
  r.data = {1, 2, 3, -2, 9, 14};  // pixels (1, 2) and (3, -2) near texton 0, (9, 14) near texton 1
  const std::vector<float> v = vladEncode(d, r, {0, 0, 1});
  ASSERT_EQ(v.size(), 4u);
  // Residual sums: texton 0 (4, 0), texton 1 (-1, 4); signed roots (2, 0, -1, 2); norm 3.
  EXPECT_NEAR(v[0], 2.0 / 3.0, 1e-6);
  EXPECT_NEAR(v[1], 0.0, 1e-6);
  EXPECT_NEAR(v[2], -1.0 / 3.0, 1e-6);
  EXPECT_NEAR(v[3], 2.0 / 3.0, 1e-6);
}

TEST(Vlad, PixelsOnTheirTextonsGiveZerosAndBadSizesGiveNothing) {
  TextonDictionary d;
  d.setCentres({0, 0, 10, 10}, 2);
  ResponseImage r;
  r.width = 2;
  r.height = 1;
  r.dims = 2;
  r.data = {0, 0, 10, 10};
  for (float x : vladEncode(d, r, {0, 1})) EXPECT_EQ(x, 0.0f);
  EXPECT_TRUE(vladEncode(d, r, {0}).empty());     // one index for two pixels
  EXPECT_TRUE(vladEncode(d, r, {0, 2}).empty());  // no texton 2
}
