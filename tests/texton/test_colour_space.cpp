// Colour planes: Lab and opponent values of known colours, gray photos, colour PNG reading.
#include <pcl_terrain/texton/colour_space.h>
#include <pcl_terrain/texton/image_io.h>

#include <gtest/gtest.h>

#include <filesystem>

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
