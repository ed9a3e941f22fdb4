// Real photos from ../shared/data/textures (never copied into the repo): read, and a small
// sanity classification of the three CC0 textures by their left/right halves.
#include <pcl_terrain/texton/image_io.h>
#include <pcl_terrain/texton/preprocess.h>
#include <pcl_terrain/texton/texton_classifier.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

using namespace pcl_terrain::texton;
namespace fs = std::filesystem;

namespace {

fs::path dataDir() {
  const char* src = std::getenv("PCL_TERRAIN_SOURCE_DIR");
  return src ? fs::path(src) / ".." / "shared" / "data" / "textures" : fs::path();
}

}  // namespace

TEST(RealTextures, JpegAndPngRead) {
  const fs::path d = dataDir();
  if (d.empty() || !fs::exists(d / "skimage_cc0_textures" / "grass.png")) GTEST_SKIP() << "no shared texture data";
  const GrayImage g = loadGrayImage((d / "skimage_cc0_textures" / "grass.png").string());
  EXPECT_EQ(g.width, 512);
  EXPECT_EQ(g.height, 512);
  const GrayImage c = loadGrayImage((d / "indoor_floor_surfaces" / "carpet" / "3.jpg").string());
  EXPECT_EQ(c.width, 768);
  EXPECT_EQ(c.height, 1024);
}

TEST(RealTextures, CcZeroTexturesRightHalvesTrainLeftHalvesTest) {
  const fs::path d = dataDir() / "skimage_cc0_textures";
  if (dataDir().empty() || !fs::exists(d / "brick.png")) GTEST_SKIP() << "no shared texture data";
  TextonParams p;
  p.downsample = 2.0;
  p.samples_per_image = 300;
  p.textons_per_class = 8;
  p.kmeans_iterations = 10;
  TextonClassifier clf(p);
  std::vector<TextonSample> train, test;
  for (const char* name : {"brick", "grass", "gravel"}) {
    const GrayImage img = loadGrayImage((d / (std::string(name) + ".png")).string());
    // The seed's split: right halves train, left halves test; 128 px tiles of each half.
    for (auto& t : tiles(crop(img, 256, 0, 256, 512), 128)) train.push_back({name, {t}});
    for (auto& t : tiles(crop(img, 0, 0, 256, 512), 128)) test.push_back({name, {t}});
  }
  ASSERT_TRUE(clf.train(train));
  int ok = 0;
  for (const auto& s : test) ok += clf.classify(s.views).label == s.label;
  EXPECT_GE(ok, static_cast<int>(test.size()) - 1) << ok << " / " << test.size();
}
