// TextonBoost: integral-image features against brute force, JointBoost on separable data,
// whole-photo and per-pixel labels on synthetic colour textures, model round trip.
#include <pcl_terrain/texton/joint_boost.h>
#include <pcl_terrain/texton/textonboost.h>
#include <pcl_terrain/texton/textonboost_io.h>
#include <pcl_terrain/texton/texture_layout.h>
#include <pcl_terrain/texton/winn_bank.h>

#include "synthetic_textures.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <random>

using namespace pcl_terrain::texton;
namespace fs = std::filesystem;

namespace {

const float kTbGreen[3] = {0.3f, 0.8f, 0.2f};
const float kTbBrown[3] = {0.7f, 0.45f, 0.2f};
const float kTbGray[3] = {0.6f, 0.6f, 0.6f};

// Three classes that differ in colour and texture: green noise, brown blobs, gray stripes.
ColourImage tbPhoto(int cls, int size, std::uint32_t seed) {
  const auto tex = test::textureClasses();
  const int t[3] = {6, 5, 1};
  const float* rgb[3] = {kTbGreen, kTbBrown, kTbGray};
  return test::tint(tex[t[cls]].make(size, seed), rgb[cls]);
}
const char* kTbNames[3] = {"grass", "earth", "paving"};

TextonBoostSettings boostSmall() {
  TextonBoostSettings p;
  p.max_side = 48;
  p.textons = 12;
  p.samples_per_image = 200;
  p.kmeans_iterations = 10;
  p.rounds = 40;
  p.pool = 200;
  p.candidates = 20;
  p.box = 12;
  p.train_stride = 4;
  p.test_stride = 2;
  return p;
}

}  // namespace

TEST(TextureLayout, IntegralSharesEqualBruteForceCounts) {
  std::mt19937 rng(5);
  const int w = 17, h = 11, k = 4;
  std::vector<int> map(w * h);
  for (int& t : map) t = static_cast<int>(rng() % k);
  const TextonIntegral ii(map, w, h, k);
  for (int trial = 0; trial < 50; ++trial) {
    const TextureLayoutFeature f = randomFeature(k, 8, rng);
    ASSERT_LT(f.x0, f.x1);
    ASSERT_LT(f.y0, f.y1);
    const int x = static_cast<int>(rng() % w), y = static_cast<int>(rng() % h);
    int count = 0, area = 0;
    for (int yy = y + f.y0; yy < y + f.y1; ++yy)
      for (int xx = x + f.x0; xx < x + f.x1; ++xx)
        if (xx >= 0 && xx < w && yy >= 0 && yy < h) {
          ++area;
          count += map[yy * w + xx] == f.texton;
        }
    EXPECT_FLOAT_EQ(ii.value(f, x, y), area ? static_cast<float>(count) / area : 0.0f)
        << "trial " << trial;
  }
  EXPECT_EQ(quantiseShare(0.0f, 32), 0);
  EXPECT_EQ(quantiseShare(1.0f, 32), 31);
  EXPECT_EQ(quantiseShare(0.25f, 32), 16);  // sqrt spacing
}

// Two features, three classes: class 0 has feature 0 high, class 1 feature 1 high, class 2
// neither. JointBoost must fit the training set and share stumps between classes.
TEST(JointBoost, FitsSeparableClassesAndSharesStumps) {
  std::mt19937 rng(11);
  const int n = 300, levels = 16;
  std::vector<int> labels(n);
  std::vector<std::uint8_t> values(2 * n);
  for (int i = 0; i < n; ++i) {
    labels[i] = i % 3;
    values[i] = static_cast<std::uint8_t>(labels[i] == 0 ? 10 + rng() % 6 : rng() % 6);
    values[n + i] = static_cast<std::uint8_t>(labels[i] == 1 ? 10 + rng() % 6 : rng() % 6);
  }
  JointBoostSettings p;
  p.rounds = 20;
  p.candidates = 4;
  const auto learners = trainJointBoost(values, 2, levels, labels, 3, p);
  ASSERT_EQ(learners.size(), 20u);
  int ok = 0, shared_by_two_or_more = 0;
  for (int i = 0; i < n; ++i) {
    double H[3] = {0, 0, 0};
    for (const auto& l : learners)
      for (int c = 0; c < 3; ++c) H[c] += l.vote(c, values[l.feature * n + i]);
    ok += std::max_element(H, H + 3) - H == labels[i];
  }
  for (const auto& l : learners)
    shared_by_two_or_more += (l.shared[0] + l.shared[1] + l.shared[2]) >= 2;
  EXPECT_EQ(ok, n);
  EXPECT_GT(shared_by_two_or_more, 0);
  EXPECT_TRUE(
      trainJointBoost(values, 2, levels, std::vector<int>(n, 0), 1, p).empty());  // one class
}

TEST(TextonBoost, WholePhotosAndPixelsOfAMixedPhoto) {
  std::vector<TextonBoostSample> train;
  for (int c = 0; c < 3; ++c)
    for (int i = 0; i < 4; ++i) train.push_back({kTbNames[c], tbPhoto(c, 48, 100 * c + i), {}});
  TextonBoostClassifier tb(boostSmall());
  ASSERT_TRUE(tb.train(train));
  EXPECT_EQ(tb.classes(), (std::vector<std::string>{"earth", "grass", "paving"}));
  EXPECT_LE(tb.features().size(), 40u);
  int ok = 0;
  for (int c = 0; c < 3; ++c)
    for (int i = 0; i < 5; ++i)
      ok += tb.classify(tbPhoto(c, 48, 9000 + 100 * c + i)).label == kTbNames[c];
  std::printf("[ rate     ] TextonBoost synthetic whole photos: %d / 15\n", ok);
  EXPECT_GE(ok, 14) << "test seeds from 9000";
  // A photo whose left half is grass and right half earth: per-pixel labels follow the halves
  // away from the boundary (the texture-layout rectangles reach +-12 px across it).
  const ColourImage g = tbPhoto(0, 48, 777), e = tbPhoto(1, 48, 778);
  ColourImage mixed(48, 48);
  for (int c = 0; c < 3; ++c)
    for (int y = 0; y < 48; ++y)
      for (int x = 0; x < 48; ++x)
        mixed.rgb[c].at(x, y) = x < 24 ? g.rgb[c].at(x, y) : e.rgb[c].at(x, y);
  const PixelLabels p = tb.labelPixels(mixed);
  ASSERT_EQ(p.width, 48);
  int left = 0, right = 0, n = 0;
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 48; ++x) {
      const std::string& l = p.classes[p.label[y * 48 + x]];
      if (x < 12) left += l == "grass";
      if (x >= 36) right += l == "earth";
      n += x < 12;
    }
  std::printf("[ rate     ] mixed photo: left quarter grass %d / %d, right quarter earth %d / %d\n",
              left, n, right, n);
  EXPECT_GE(left, 0.8 * n);
  EXPECT_GE(right, 0.8 * n);
  EXPECT_NEAR(p.shares[0] + p.shares[1] + p.shares[2], 1.0, 1e-9);
}

TEST(TextonBoost, PixelLabelMapsTrainAndModelsRoundTrip) {
  // Training from mixed photos with label maps only: left grass, right paving, a void column.
  std::vector<TextonBoostSample> train;
  for (int i = 0; i < 4; ++i) {
    const ColourImage a = tbPhoto(0, 48, 40 + i), b = tbPhoto(2, 48, 60 + i);
    TextonBoostSample s;
    s.image = ColourImage(48, 48);
    s.pixels.width = s.pixels.height = 48;
    s.pixels.names = {"grass", "paving"};
    for (int y = 0; y < 48; ++y)
      for (int x = 0; x < 48; ++x) {
        for (int c = 0; c < 3; ++c)
          s.image.rgb[c].at(x, y) = x < 24 ? a.rgb[c].at(x, y) : b.rgb[c].at(x, y);
        s.pixels.index.push_back(x == 24 ? -1 : x < 24 ? 0 : 1);
      }
    train.push_back(std::move(s));
  }
  TextonBoostClassifier tb(boostSmall());
  ASSERT_TRUE(tb.train(train));
  EXPECT_EQ(tb.classify(tbPhoto(0, 48, 5)).label, "grass");
  EXPECT_EQ(tb.classify(tbPhoto(2, 48, 6)).label, "paving");
  const fs::path f =
      fs::temp_directory_path() / ("textonboost_" + std::to_string(::getpid()) + ".json");
  saveTextonBoost(tb, f.string());
  const TextonBoostClassifier back = loadTextonBoost(f.string());
  for (int i = 0; i < 3; ++i) {
    const ColourImage img = tbPhoto(i % 3, 40, 300 + i);
    const PixelLabels a = tb.labelPixels(img), b = back.labelPixels(img);
    EXPECT_EQ(a.label, b.label);  // bit-identical model: identical labels
    EXPECT_EQ(a.shares, b.shares);
  }
  EXPECT_THROW(loadModel(f.string()), ModelError);  // not a texton model
  fs::remove(f);
  // Bad input: label map of the wrong size, one class only.
  TextonBoostSample bad = train[0];
  bad.pixels.width = 10;
  EXPECT_FALSE(TextonBoostClassifier(boostSmall()).train({bad}));
  EXPECT_FALSE(TextonBoostClassifier(boostSmall())
                   .train({{"grass", tbPhoto(0, 32, 1), {}}, {"grass", tbPhoto(0, 32, 2), {}}}));
  TextonBoostSettings p = boostSmall();
  p.levels = 300;
  EXPECT_THROW(TextonBoostClassifier{p}, std::invalid_argument);
}

TEST(TextonBoost, WinnBankHasSeventeenResponsesAndSeesColour) {
  const ColourImage green = tbPhoto(0, 24, 1);
  const ResponseImage r = winnResponses(green);
  EXPECT_EQ(r.dims, kWinnDims);
  EXPECT_EQ(r.pixels(), 24u * 24u);
  // Green: Lab a < 0 in the smoothed planes (response 1 = sigma 1 on a).
  EXPECT_LT(r.pixel(300)[1], -0.1f);
}
