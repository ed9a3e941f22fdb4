// Model save/load: identical classifications after a round trip; bad model files named.
#include <pcl_terrain/texton/image_io.h>
#include <pcl_terrain/texton/model_io.h>
#include <pcl_terrain/texton/texton_map.h>

#include "support/test_files.h"
#include "support/thrown_message.h"
#include "synthetic_textures.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

using namespace pcl_terrain::texton;
namespace fs = std::filesystem;

namespace {

TextonClassifier trainedSmall() {
  TextonSettings p;
  p.samples_per_image = 200;
  p.textons_per_class = 5;
  p.kmeans_iterations = 10;
  p.bins = BinMode::Soft;  // soft bins exercise the distances' precision more than hard counts
  TextonClassifier clf(p);
  std::vector<TextonSample> train;
  const auto classes = test::textureClasses();
  for (std::size_t c = 0; c < 4; ++c)
    for (int i = 0; i < 2; ++i)
      train.push_back(
          {classes[c].name, {classes[c].make(40, static_cast<std::uint32_t>(c * 10 + i))}});
  EXPECT_TRUE(clf.train(train));
  return clf;
}

std::string modelError(const std::string& path) {
  return pcl_terrain::test::thrownMessage<ModelError>([&] { loadModel(path); });
}

}  // namespace

TEST(ModelIo, RoundTripGivesIdenticalClassifications) {
  const TextonClassifier a = trainedSmall();
  const fs::path p =
      fs::temp_directory_path() / ("texton_model_" + std::to_string(::getpid()) + ".json");
  saveModel(a, p.string());
  const TextonClassifier b = loadModel(p.string());
  EXPECT_EQ(b.dictionary().centres(), a.dictionary().centres());
  EXPECT_EQ(b.features().colourDictionary().centres(), a.features().colourDictionary().centres());
  EXPECT_EQ(b.classifier().svm().weights(), a.classifier().svm().weights());
  EXPECT_EQ(b.classifier().classes(), a.classifier().classes());
  EXPECT_EQ(b.settings().bins, BinMode::Soft);
  const auto classes = test::textureClasses();
  for (std::size_t c = 0; c < 4; ++c)
    for (int i = 0; i < 3; ++i) {
      const GrayImage img = classes[c].make(40, static_cast<std::uint32_t>(5000 + c * 10 + i));
      const TextonResult ra = a.classify({img}), rb = b.classify({img});
      EXPECT_EQ(ra.label, rb.label);
      EXPECT_EQ(ra.best_distance, rb.best_distance);  // bit-identical, not merely close
      EXPECT_EQ(ra.second_distance, rb.second_distance);
    }
  fs::remove(p);
}

TEST(ModelIo, TruncatedOtherVersionAndForeignFilesAreNamed) {
  const TextonClassifier a = trainedSmall();
  const fs::path d = fs::temp_directory_path();
  const fs::path good = d / ("texton_good_" + std::to_string(::getpid()) + ".json");
  saveModel(a, good.string());
  const std::string text = pcl_terrain::test::readBytes(good.string());
  const fs::path trunc = d / ("texton_trunc_" + std::to_string(::getpid()) + ".json");
  std::ofstream(trunc) << text.substr(0, text.size() / 2);
  EXPECT_NE(modelError(trunc.string()).find(trunc.string() + ": truncated or corrupt"),
            std::string::npos);

  const fs::path v2 = d / ("texton_v2_" + std::to_string(::getpid()) + ".json");
  std::string other = text;
  const auto pos = other.find("\"version\":2");
  ASSERT_NE(pos, std::string::npos);
  other.replace(pos, 11, "\"version\":3");
  std::ofstream(v2) << other;
  EXPECT_NE(modelError(v2.string()).find("version 3"), std::string::npos);

  const fs::path foreign = d / ("texton_foreign_" + std::to_string(::getpid()) + ".json");
  std::ofstream(foreign) << "{\"hello\": 1}";
  EXPECT_NE(modelError(foreign.string()).find("not a pcl_terrain texton model"), std::string::npos);
  EXPECT_NE(modelError((d / "no_such_model.json").string())
                .find("cannot read model file: file not found"),
            std::string::npos);
  for (const auto& f : {good, trunc, v2, foreign}) fs::remove(f);
}

// Issue 7's tool wrote version 1: one gray dictionary and the 1-NN training histograms. Such a
// file still loads, as the gray 1-NN pipeline it was made with.
TEST(ModelIo, VersionOneModelsStillLoadAsGrayNearestNeighbour) {
  const fs::path p =
      fs::temp_directory_path() / ("texton_v1_" + std::to_string(::getpid()) + ".json");
  std::ofstream(p) << R"({"format":"pcl_terrain_texton_model","version":1,
    "params":{"bank":"seed15","textons":2,"bins":"hard","distance":"chi2","weber":false,"normalise_contrast":false},
    "dims":15,"textons":[)"
                   << std::string("0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,1,1,1,1,1,1,1,1,1,1,1,1,1,1,1")
                   << R"(],"labels":["dark","bright"],"histograms":[[1,0],[0,1]]})";
  const TextonClassifier c = loadModel(p.string());
  EXPECT_EQ(c.settings().classifier, ClassifierType::NearestNeighbour);
  EXPECT_FALSE(c.settings().usesColour());
  EXPECT_FALSE(c.settings().vlad);
  EXPECT_EQ(c.settings().distance, DistanceType::ChiSquared);
  ASSERT_EQ(c.dictionary().size(), 2);
  // A histogram all in texton 1 is the "bright" training histogram: distance 0.
  const TextonResult r = c.classifyFeature({0.0f, 1.0f});
  EXPECT_EQ(r.label, "bright");
  EXPECT_DOUBLE_EQ(r.best_distance, 0.0);
  EXPECT_DOUBLE_EQ(r.second_distance, 1.0);  // chi2 0.5 sum (a - b)^2 / (a + b) of [1, 0] vs [0, 1]
  fs::remove(p);
}

TEST(TextonMap, RendersOneColourPerTextonAsPng) {
  const TextonClassifier clf = trainedSmall();
  const GrayImage img = test::textureClasses()[0].make(40, 77);
  int w = 0, h = 0;
  const std::vector<int> map = clf.textonMap(img, &w, &h);
  ASSERT_EQ(w, 40);
  ASSERT_EQ(h, 40);
  ASSERT_EQ(map.size(), 1600u);
  for (int t : map) {
    EXPECT_GE(t, 0);
    EXPECT_LT(t, clf.dictionary().size());
  }
  const fs::path p =
      fs::temp_directory_path() / ("texton_map_" + std::to_string(::getpid()) + ".png");
  writeTextonMapPng(p.string(), map, w, h);
  const GrayImage back = loadGrayImage(p.string());
  EXPECT_EQ(back.width, 40);
  EXPECT_EQ(back.height, 40);
  // Pixels with the same texton have the same colour, hence the same gray.
  std::uint8_t rgb[3];
  textonColour(map[0], rgb);
  EXPECT_NEAR(back.data[0], (rgb[0] + rgb[1] + rgb[2]) / (3.0f * 255.0f), 1e-6);
  fs::remove(p);
}
