// Real photos from ../shared/data/textures (never copied into the repo): read, a small sanity
// classification of the three CC0 textures by their left/right halves, and a reduced
// photo-disjoint split of the outdoor deep_pavements_dev photos (the full figures are in
// docs/TEXTON.md).
#include <pcl_terrain/texton/dataset.h>
#include <pcl_terrain/texton/image_io.h>
#include <pcl_terrain/texton/preprocess.h>
#include <pcl_terrain/texton/texton_classifier.h>

#include <gtest/gtest.h>

#include <algorithm>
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
  if (d.empty() || !fs::exists(d / "skimage_cc0_textures" / "grass.png"))
    GTEST_SKIP() << "no shared texture data";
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
  TextonSettings p = TextonSettings::grayHistogram();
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

namespace {

// The first `per_class` photos (name order) of every class, shrunk so the longer side is <= side
// px.
void loadPavements(const fs::path& dir, int per_class, int side, std::vector<TextonSample>& out) {
  for (const auto& e : scanClassDirectory(dir.string(), false)) {
    if (std::count_if(out.begin(), out.end(),
                      [&](const TextonSample& s) { return s.label == e.label; }) >= per_class)
      continue;
    ColourImage img = loadColourImage(e.path);
    const double f = static_cast<double>(std::max(img.width(), img.height())) / side;
    if (f > 1.0)
      for (auto& plane : img.rgb) plane = downsample(plane, f);
    out.push_back({e.label, {std::move(img)}});
  }
}

double splitRate(const TextonSettings& p, const std::vector<TextonSample>& all,
                 const std::vector<bool>& is_train) {
  std::vector<TextonSample> train, test;
  for (std::size_t i = 0; i < all.size(); ++i) (is_train[i] ? train : test).push_back(all[i]);
  TextonClassifier clf(p);
  if (!clf.train(train)) return -1.0;
  int ok = 0;
  for (const auto& s : test) ok += clf.classify(s.views).label == s.label;
  return static_cast<double>(ok) / test.size();
}

}  // namespace

// 10 classes x 16 photos (the first in name order), shrunk to 128 px, split photo-disjointly
// 8 / 8 per class with split seed 42 (pipeline seed 1). Measured 2026-12-18: default 71.2 %,
// gray (issue 7's default) 38.8 % (80 test photos: one photo is 1.25 points). Bounds: the default
// at least 65 % (chance is 10 %) and at least 20 points above the gray pipeline.
TEST(RealTextures, DeepPavementsPhotoDisjointDefaultBeatsGray) {
  const fs::path d = dataDir() / "deep_pavements_dev";
  if (dataDir().empty() || !fs::exists(d / "SOURCE.md"))
    GTEST_SKIP() << "no deep_pavements_dev data";
  std::vector<TextonSample> all;
  loadPavements(d, 16, 128, all);
  ASSERT_EQ(all.size(), 160u);
  std::vector<std::string> labels;
  for (const auto& s : all) labels.push_back(s.label);
  const std::vector<bool> is_train = randomSplit(labels, 8, 42);
  const double def = splitRate(TextonSettings(), all, is_train);
  const double gray = splitRate(TextonSettings::grayHistogram(), all, is_train);
  std::printf(
      "[ rate     ] deep_pavements_dev 8/8 per class at 128 px: default %.1f %%, gray %.1f %%\n",
      100.0 * def, 100.0 * gray);
  EXPECT_GE(def, 0.65);
  EXPECT_GE(def, gray + 0.20);
}
