// The fast image -> histogram path (cached FFT spectra, fused MR8 max, brute-force nearest
// texton) against the path it replaced (applyLegacy, nearestFlann), which stays callable.
#include <pcl_terrain/texton/filter_bank.h>
#include <pcl_terrain/texton/kmeans.h>
#include <pcl_terrain/texton/preprocess.h>
#include <pcl_terrain/texton/texton_dictionary.h>
#include <pcl_terrain/texton/texton_histogram.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

using namespace pcl_terrain::texton;

namespace {

GrayImage smoothRandomImage(int w, int h, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  GrayImage img(w, h);
  for (auto& v : img.data) v = u(rng);
  return gaussianBlur(img, 1.0);  // some structure for every filter scale
}

float maxResponseDiff(const ResponseImage& a, const ResponseImage& b) {
  float m = 0.0f;
  for (std::size_t i = 0; i < a.data.size(); ++i) m = std::max(m, std::fabs(a.data[i] - b.data[i]));
  return m;
}

TextonDictionary fastPathDictionary(const ResponseImage& r, int k) {
  KMeansParams km;
  km.k = k;
  km.max_iterations = 10;
  TextonDictionary d;
  d.setCentres(kmeans(r.data, r.dims, km), r.dims);
  return d;
}

}  // namespace

// Responses after Weber are O(1) (log1p of the norm); both paths are float FFTs / float sums,
// so they agree to a few float roundings: tolerance 2e-5 absolute.
TEST(FastPaths, BankApplyEqualsLegacyForEveryBankAndAcrossSizes) {
  for (BankType t : {BankType::Seed15, BankType::LM, BankType::Schmid, BankType::MR8}) {
    const FilterBank bank(t);
    for (const auto& [w, h] : {std::pair{61, 47}, std::pair{40, 33}, std::pair{61, 47}}) {  // cache hit, miss, hit
      const GrayImage img = normaliseContrast(smoothRandomImage(w, h, 7u + w));
      for (bool weber : {false, true}) {
        const ResponseImage fast = bank.apply(img, weber), legacy = bank.applyLegacy(img, weber);
        ASSERT_EQ(fast.dims, legacy.dims);
        ASSERT_EQ(fast.data.size(), legacy.data.size());
        EXPECT_LT(maxResponseDiff(fast, legacy), 2e-5f) << toString(t) << " " << w << "x" << h << " weber " << weber;
      }
    }
  }
  const FilterBank vgg(BankType::MR8, false);  // MR8 without |edge|
  const GrayImage img = normaliseContrast(smoothRandomImage(50, 50, 3));
  EXPECT_LT(maxResponseDiff(vgg.apply(img, true), vgg.applyLegacy(img, true)), 2e-5f);
}

TEST(FastPaths, BankCopiesShareTheCacheAndStayCorrect) {
  const FilterBank a(BankType::MR8);
  const GrayImage img = normaliseContrast(smoothRandomImage(45, 45, 11));
  const ResponseImage first = a.apply(img, true);
  const FilterBank b = a;
  EXPECT_EQ(b.apply(img, true).data, first.data);  // the same cached spectra: bit-identical
}

// Brute force and FLANN's exact k-d tree sum the same squares in different orders: indices agree
// except on ties within float rounding, distances to 1e-5 relative.
TEST(FastPaths, NearestEqualsFlannForHardAndSoftNeighbours) {
  for (BankType t : {BankType::Seed15, BankType::MR8}) {
    const FilterBank bank(t);
    const ResponseImage r = bank.apply(normaliseContrast(smoothRandomImage(70, 53, 5)), true);
    const TextonDictionary dict = fastPathDictionary(r, 100);
    for (int knn : {1, 8}) {
      std::vector<int> fi, li;
      std::vector<float> fd, ld;
      dict.nearest(r, knn, fi, fd);
      dict.nearestFlann(r, knn, li, ld);
      ASSERT_EQ(fi.size(), li.size());
      int differing = 0;
      for (std::size_t i = 0; i < fi.size(); ++i) {
        EXPECT_NEAR(fd[i], ld[i], 1e-5f * std::max(1.0f, ld[i])) << i;
        if (fi[i] != li[i]) ++differing;
      }
      EXPECT_LE(differing, static_cast<int>(fi.size() / 1000)) << toString(t) << " knn " << knn;
    }
  }
}

TEST(FastPaths, HistogramEqualsLegacyPath) {
  const FilterBank bank(BankType::MR8);
  const GrayImage img = normaliseContrast(smoothRandomImage(80, 64, 9));
  const ResponseImage legacy = bank.applyLegacy(img, true);
  const TextonDictionary dict = fastPathDictionary(legacy, 100);
  const std::vector<float> fast = textonHistogram(dict, bank.apply(img, true), BinMode::Hard);
  std::vector<int> idx;
  std::vector<float> d2;
  dict.nearestFlann(legacy, 1, idx, d2);
  std::vector<float> old(dict.size(), 0.0f);
  for (int i : idx) old[i] += 1.0f / static_cast<float>(idx.size());
  float l1 = 0.0f;
  for (std::size_t i = 0; i < old.size(); ++i) l1 += std::fabs(old[i] - fast[i]);
  EXPECT_LE(l1, 2.0f / static_cast<float>(idx.size()));  // at most one pixel moved bins
}
