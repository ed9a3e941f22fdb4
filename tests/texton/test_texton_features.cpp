// The feature vector: block layout, crops at several scales, fusion of views, gray vs colour
// photos.
#include <pcl_terrain/texton/texton_features.h>

#include "synthetic_textures.h"

#include <gtest/gtest.h>

#include <numeric>

using namespace pcl_terrain::texton;

namespace {

TextonSettings small() {
  TextonSettings p;  // the default: colour, VLAD, SVM
  p.textons = 6;
  p.colour_textons = 4;
  p.samples_per_image = 200;
  p.kmeans_iterations = 5;
  return p;
}

const float kGreen[3] = {0.3f, 0.8f, 0.2f};
const float kBrown[3] = {0.6f, 0.4f, 0.2f};

}  // namespace

TEST(TextonFeatures, LayoutIsColourThenTextonsPerScaleThenVlad) {
  TextonSettings p = small();
  p.scales = {1.0, 2.0};
  TextonFeatures f(p);
  const auto classes = test::textureClasses();
  const FeatureMaps a = f.maps(test::tint(classes[0].make(40, 1), kGreen));
  const FeatureMaps b = f.maps(test::tint(classes[4].make(40, 2), kBrown));
  ASSERT_EQ(a.texture.size(), 2u);
  EXPECT_EQ(a.texture[0].width, 40);
  EXPECT_EQ(a.texture[1].width, 20);
  EXPECT_EQ(a.colour.dims, 3);
  ASSERT_TRUE(f.learn({&a, &b}, {"green", "brown"}));
  EXPECT_EQ(f.histogramDims(), 4 + 6 + 6);
  EXPECT_EQ(f.featureDims(), 4 + 6 + 6 + 2 * 6 * 15);
  const std::vector<float> v = f.feature(a);
  ASSERT_EQ(v.size(), static_cast<std::size_t>(f.featureDims()));
  // Block sums: colour = colour_weight, each scale's histogram = 1 / 2; each VLAD block has norm 1
  // / sqrt 2.
  EXPECT_NEAR(std::accumulate(v.begin(), v.begin() + 4, 0.0), 0.5, 1e-6);
  EXPECT_NEAR(std::accumulate(v.begin() + 4, v.begin() + 10, 0.0), 0.5, 1e-6);
  EXPECT_NEAR(std::accumulate(v.begin() + 10, v.begin() + 16, 0.0), 0.5, 1e-6);
  double n2 = 0.0;
  for (std::size_t i = 16; i < 16 + 90; ++i) n2 += v[i] * v[i];
  EXPECT_NEAR(n2, 0.5, 1e-5);
}

TEST(TextonFeatures, CropsMapEveryScaleAndFusingEqualViewsChangesNothing) {
  TextonSettings p = small();
  p.scales = {1.0, 4.0};
  TextonFeatures f(p);
  const FeatureMaps m = f.maps(test::tint(test::textureClasses()[1].make(48, 3), kGreen));
  const FeatureMaps c = cropMaps(m, 10, 6, 20, 21);
  EXPECT_EQ(c.width, 20);
  EXPECT_EQ(c.height, 21);
  EXPECT_EQ(c.texture[0].width, 20);
  EXPECT_EQ(c.texture[1].width, 6);   // columns floor(10 / 4) = 2 .. ceil(30 / 4) = 8
  EXPECT_EQ(c.texture[1].height, 6);  // rows floor(6 / 4) = 1 .. ceil(27 / 4) = 7
  EXPECT_EQ(c.colour.width, 20);
  ASSERT_TRUE(f.learn({&m}, {"green"}));
  const std::vector<float> v = f.feature(c);
  const std::vector<float> fused = f.fuse({v, v});
  ASSERT_EQ(fused.size(), v.size());
  for (std::size_t i = 0; i < v.size(); ++i) EXPECT_NEAR(fused[i], v[i], 1e-6) << i;
}

TEST(TextonFeatures, GrayPhotoInAColourModelHasNoChroma) {
  TextonFeatures f(small());
  const GrayImage g = test::textureClasses()[2].make(32, 4);
  const FeatureMaps m = f.maps(g);
  ASSERT_EQ(m.colour.dims, 3);
  for (std::size_t q = 0; q < m.colour.pixels(); ++q) {
    EXPECT_NEAR(m.colour.pixel(q)[1], 0.0f, 1e-5);
    EXPECT_NEAR(m.colour.pixel(q)[2], 0.0f, 1e-5);
  }
  // The gray path and the colour path of the same gray photo give the same maps.
  const FeatureMaps mc = f.maps(ColourImage(g));
  ASSERT_EQ(mc.texture[0].data.size(), m.texture[0].data.size());
  for (std::size_t i = 0; i < m.texture[0].data.size(); ++i)
    EXPECT_NEAR(mc.texture[0].data[i], m.texture[0].data[i], 1e-5);
  for (std::size_t i = 0; i < m.colour.data.size(); ++i)
    EXPECT_NEAR(mc.colour.data[i], m.colour.data[i], 1e-4);
  TextonFeatures gray(TextonSettings::grayHistogram());
  EXPECT_EQ(gray.maps(g).colour.pixels(), 0u);
}
