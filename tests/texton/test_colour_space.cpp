// Colour planes: Lab and opponent values of known colours, gray photos, colour PNG reading.
#include <pcl_terrain/texton/colour_space.h>
#include <pcl_terrain/texton/image_io.h>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <random>

using namespace pcl_terrain::texton;

namespace {

ColourImage solid(float r, float g, float b) {
  ColourImage img(2, 2);
  for (std::size_t i = 0; i < 4; ++i) {
    img.rgb[0].data[i] = r;
    img.rgb[1].data[i] = g;
    img.rgb[2].data[i] = b;
  }
  return img;
}

}  // namespace

// Reference values: CIE L*a*b* (D65) of sRGB white, red and mid gray, as every colour
// calculator gives them (L* 100 / 53.24 / 53.39; a*, b* 0 / (80.09, 67.20) / 0), divided by 100.
TEST(ColourSpace, LabOfWhiteRedAndGray) {
  const auto white = convertColour(solid(1, 1, 1), ColourSpace::Lab);
  EXPECT_NEAR(white[0].data[0], 1.0, 1e-4);
  EXPECT_NEAR(white[1].data[0], 0.0, 1e-4);
  EXPECT_NEAR(white[2].data[0], 0.0, 1e-4);
  const auto red = convertColour(solid(1, 0, 0), ColourSpace::Lab);
  EXPECT_NEAR(red[0].data[3], 0.5324, 2e-4);
  EXPECT_NEAR(red[1].data[3], 0.8009, 2e-4);
  EXPECT_NEAR(red[2].data[3], 0.6720, 2e-4);
  const auto gray = convertColour(solid(0.5f, 0.5f, 0.5f), ColourSpace::Lab);
  EXPECT_NEAR(gray[0].data[0], 0.5339, 2e-4);
  EXPECT_NEAR(gray[1].data[0], 0.0, 1e-4);
}

TEST(ColourSpace, OpponentAndGrayPlanes) {
  const auto o = convertColour(solid(0.9f, 0.3f, 0.0f), ColourSpace::Opponent);
  ASSERT_EQ(o.size(), 3u);
  EXPECT_NEAR(o[0].data[0], 0.4, 1e-6);  // (R + G + B) / 3
  EXPECT_NEAR(o[1].data[0], 0.3, 1e-6);  // (R - G) / 2
  EXPECT_NEAR(o[2].data[0], 0.3, 1e-6);  // (R + G - 2B) / 4
  const auto g = convertColour(solid(0.9f, 0.3f, 0.0f), ColourSpace::Gray);
  ASSERT_EQ(g.size(), 1u);
  EXPECT_NEAR(g[0].data[0], 0.4, 1e-6);
  EXPECT_EQ(pcl_terrain::fromStringOrThrow<ColourSpace>("lab"), ColourSpace::Lab);
  EXPECT_THROW(pcl_terrain::fromStringOrThrow<ColourSpace>("hsv"), std::invalid_argument);
}

TEST(ColourSpace, GrayPhotoHasZeroChromaInEverySpace) {
  GrayImage g(3, 1);
  g.data = {0.1f, 0.5f, 0.9f};
  for (ColourSpace s : {ColourSpace::Opponent, ColourSpace::Lab}) {
    const auto p = convertColour(ColourImage(g), s);
    for (int c = 1; c < 3; ++c)
      for (float v : p[c].data) EXPECT_NEAR(v, 0.0f, 1e-5) << toString(s);
  }
}

TEST(ColourSpace, ColourPngReadsThreePlanesAndGrayIsTheirMean) {
  const auto p = std::filesystem::temp_directory_path() /
                 ("texton_rgb_" + std::to_string(::getpid()) + ".png");
  const int w = 8, h = 8;
  std::vector<std::uint8_t> rgb(w * h * 3, 0);
  rgb[0] = 255;                    // top-left red
  rgb[(w * h - 1) * 3 + 1] = 102;  // bottom-right green 0.4
  writeRgbPng(p.string(), w, h, rgb);
  const ColourImage c = loadColourImage(p.string());
  EXPECT_FLOAT_EQ(c.rgb[0].at(0, 0), 1.0f);
  EXPECT_FLOAT_EQ(c.rgb[1].at(0, 0), 0.0f);
  EXPECT_FLOAT_EQ(c.rgb[1].at(w - 1, h - 1), 0.4f);
  EXPECT_NEAR(toGray(c).at(0, 0), 1.0f / 3.0f, 1e-6);
  EXPECT_NEAR(loadGrayImage(p.string()).at(w - 1, h - 1), 0.4f / 3.0f, 1e-6);
  std::filesystem::remove(p);
}

// convertColour's Lab path (float start + Newton steps in double, vectorised) against the
// std::pow / std::cbrt definition: the float planes must be identical, on 250,000 fixed-seed
// random colours, every 8-bit level of each channel against random partners, and values outside
// [0, 1] (the std fallbacks beyond the fast ranges). NaN must stay NaN.
TEST(ColourSpace, FastLabEqualsReferenceExactly) {
  std::mt19937 rng(20261225);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  ColourImage img(500, 502);
  for (int c = 0; c < 3; ++c)
    for (auto& v : img.rgb[c].data) v = unit(rng);
  std::size_t i = 250000;
  for (int level = 0; level < 256; ++level)
    for (int c = 0; c < 3; ++c, ++i)
      for (int k = 0; k < 3; ++k)
        img.rgb[k].data[i] = k == c ? level / 255.0f : static_cast<float>(rng() % 256) / 255.0f;
  const float odd[] = {-1.0f,      -0.0f,      0.0f,  0.04045f,
                       0.0404501f, 1.0000001f, 1.5f,  4.3f,
                       1e6f,       3e19f,      1e30f, std::numeric_limits<float>::infinity()};
  for (float v : odd)
    for (int c = 0; c < 3; ++c, ++i)
      for (int k = 0; k < 3; ++k) img.rgb[k].data[i] = k == c ? v : 0.5f;
  img.rgb[1].data[i++] = std::numeric_limits<float>::quiet_NaN();
  ASSERT_LE(i, img.rgb[0].size());
  const auto fast = convertColour(img, ColourSpace::Lab);
  const auto ref = convertColourReference(img, ColourSpace::Lab);
  for (int c = 0; c < 3; ++c) {
    std::size_t differ = 0, first = 0;
    for (std::size_t p = 0; p < ref[c].size(); ++p) {
      const float a = fast[c].data[p], b = ref[c].data[p];
      if (!(a == b || (std::isnan(a) && std::isnan(b))) && differ++ == 0) first = p;
    }
    EXPECT_EQ(differ, 0u) << "plane " << c << ", first at pixel " << first << ": "
                          << fast[c].data[first] << " vs " << ref[c].data[first];
  }
  EXPECT_TRUE(std::isnan(fast[0].data[i - 1]));
}
