// The fast image -> histogram path (cached FFT spectra, fused MR8 max, brute-force nearest
// texton) against the path it replaced (applyLegacy, nearestFlann), which stays callable.
#include <pcl_terrain/texton/convolution.h>
#include <pcl_terrain/texton/filter_bank.h>
#include <pcl_terrain/texton/kmeans.h>
#include <pcl_terrain/texton/preprocess.h>
#include <pcl_terrain/texton/texton_dictionary.h>
#include <pcl_terrain/texton/texton_histogram.h>

#include "synthetic_textures.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <tuple>

using namespace pcl_terrain::texton;

namespace {

GrayImage smoothRandomImage(int w, int h, std::uint32_t seed) {
  return gaussianBlur(test::uniformNoise(w, h, seed), 1.0);  // some structure for every scale
}

float maxResponseDiff(const ResponseImage& a, const ResponseImage& b) {
  float m = 0.0f;
  for (std::size_t i = 0; i < a.data.size(); ++i) m = std::max(m, std::fabs(a.data[i] - b.data[i]));
  return m;
}

TextonDictionary fastPathDictionary(const ResponseImage& r, int k) {
  KMeansSettings km;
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
    for (const auto& [w, h] :
         {std::pair{61, 47}, std::pair{40, 33}, std::pair{61, 47}}) {  // cache hit, miss, hit
      const GrayImage img = normaliseContrast(smoothRandomImage(w, h, 7u + w));
      for (bool weber : {false, true}) {
        const ResponseImage fast = bank.apply(img, weber), legacy = bank.applyLegacy(img, weber);
        ASSERT_EQ(fast.dims, legacy.dims);
        ASSERT_EQ(fast.data.size(), legacy.data.size());
        EXPECT_LT(maxResponseDiff(fast, legacy), 2e-5f)
            << toString(t) << " " << w << "x" << h << " weber " << weber;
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

namespace {

// The literal argmin over every texton (first index on ties, nothing for a NaN): the reference.
std::pair<int, float> literalNearestTexton(const ResponseImage& r, const TextonDictionary& dict,
                                           std::size_t p) {
  int best = 0;
  float bd = std::numeric_limits<float>::infinity();
  for (int j = 0; j < dict.size(); ++j) {
    float s = 0.0f;
    for (int d = 0; d < r.dims; ++d) {
      const float t = r.pixel(p)[d] - dict.centres()[static_cast<std::size_t>(j) * r.dims + d];
      s += t * t;
    }
    if (s < bd) {
      bd = s;
      best = j;
    }
  }
  return {best, bd};
}

std::vector<TextonKernel> fastPathKernels() {
  std::vector<TextonKernel> k{TextonKernel::Portable};
  if (textonKernelSupported(TextonKernel::Avx2)) k.push_back(TextonKernel::Avx2);
  return k;
}

}  // namespace

// The register-blocked plan loops add the same taps in the same order as the plain ones: the
// portable kernel gives equal bits; the AVX2 kernel fuses each multiply-add (one rounding instead
// of two), so it is held to 1e-5 x max |input| (a float rounding per tap of an L1-normalised
// kernel). Every bank filter (dense and separable plans), odd sizes and widths
// that are not a multiple of 4 or 8 (the vector tails), 1-pixel images included.
TEST(FastPaths, PlanKernelsMatchThePlainLoops) {
  for (BankType t : {BankType::Seed15, BankType::MR8}) {
    const FilterBank bank(t);
    for (const auto& [w, h] :
         {std::pair{37, 29}, std::pair{1, 1}, std::pair{8, 3}, std::pair{45, 50}}) {
      const GrayImage img = normaliseContrast(smoothRandomImage(w, h, 13u + w));
      float max_in = 0.0f;
      for (float v : img.data) max_in = std::max(max_in, std::fabs(v));
      for (const Kernel& k : bank.kernels()) {
        const ConvolutionPlan plan(k);
        const GrayImage plain = plan.apply(img);
        for (TextonKernel kernel : fastPathKernels()) {
          std::vector<float> out(img.size(), -1.0f);
          plan.applyTo(img, out.data(), kernel);
          if (kernel == TextonKernel::Portable) {
            ASSERT_EQ(out, plain.data)
                << toString(t) << " " << w << "x" << h << " rank " << plan.rank();
          } else {
            for (std::size_t i = 0; i < out.size(); ++i)
              ASSERT_NEAR(out[i], plain.data[i], 1e-5f * max_in)
                  << toString(t) << " " << w << "x" << h << " rank " << plan.rank() << " "
                  << toString(kernel) << " px " << i;
          }
        }
      }
    }
  }
}

// The kernels agree: responses within the plan loops' FMA tolerance above (the FFT lanes are
// bit-identical), and on the same responses the same nearest textons, bit for bit (the nearest
// search re-checks its FMA screen exactly).
TEST(FastPaths, PortableAndDispatchedKernelsAgree) {
  const FilterBank bank(BankType::MR8);
  for (const auto& [w, h] : {std::pair{61, 47}, std::pair{33, 9}}) {
    const GrayImage img = normaliseContrast(smoothRandomImage(w, h, 21u + w));
    const ResponseImage portable = bank.apply(img, true, TextonKernel::Portable);
    EXPECT_LT(maxResponseDiff(portable, bank.applyLegacy(img, true)), 2e-5f);
    const TextonDictionary dict =
        fastPathDictionary(portable, 37);  // 37 textons: not a multiple of any width
    std::vector<int> pi, ai;
    std::vector<float> pd, ad;
    dict.nearest(portable, 1, pi, pd, TextonKernel::Portable);
    for (TextonKernel kernel : fastPathKernels()) {
      const ResponseImage r = bank.apply(img, true, kernel);
      EXPECT_LT(maxResponseDiff(r, portable), 2e-5f) << w << "x" << h << " " << toString(kernel);
      dict.nearest(portable, 1, ai, ad, kernel);
      EXPECT_EQ(ai, pi) << toString(kernel);
      EXPECT_EQ(ad, pd) << toString(kernel);
    }
  }
}

// The pruned nearest search is exact: against a literal argmin (first index on ties) over every
// texton, on pixel counts that leave a partial last vector, for every kernel.
TEST(FastPaths, PrunedNearestEqualsLiteralArgmin) {
  const FilterBank bank(BankType::Seed15);
  const ResponseImage r =
      bank.apply(normaliseContrast(smoothRandomImage(23, 7, 31)), true);  // 161 px, 15 dims
  const TextonDictionary dict = fastPathDictionary(r, 19);
  for (TextonKernel kernel : fastPathKernels()) {
    std::vector<int> idx;
    std::vector<float> d2;
    dict.nearest(r, 1, idx, d2, kernel);
    ASSERT_EQ(idx.size(), r.pixels());
    for (std::size_t p = 0; p < r.pixels(); ++p) {
      const auto [best, bd] = literalNearestTexton(r, dict, p);
      ASSERT_EQ(idx[p], best) << "pixel " << p << " " << toString(kernel);
      ASSERT_EQ(d2[p], bd) << "pixel " << p;
    }
  }
}

// The screen (|c|^2 - 2 x.c, fused on AVX2) must hand near ties and non-finite pixels to the
// literal loop: exact duplicate textons (the lower index wins), pixels on textons (distance 0),
// pixels halfway between two textons, NaN and infinite responses; 8 dims, 37 pixels.
TEST(FastPaths, ScreenedNearestKeepsTiesAndNonFinitePixelsExact) {
  std::mt19937 rng(3);
  std::normal_distribution<float> g(0.0f, 1.0f);
  const int dims = 8, k = 10;
  std::vector<float> c(static_cast<std::size_t>(k) * dims);
  for (auto& v : c) v = g(rng);
  std::copy(c.begin() + 2 * dims, c.begin() + 3 * dims,
            c.begin() + 6 * dims);  // texton 6 == texton 2
  TextonDictionary dict;
  dict.setCentres(c, dims);
  ResponseImage r;
  r.width = 37;
  r.height = 1;
  r.dims = dims;
  for (int j = 0; j < k; ++j)
    r.data.insert(r.data.end(), c.begin() + j * dims, c.begin() + (j + 1) * dims);
  for (int j = 0; j + 1 < k; ++j)
    for (int d = 0; d < dims; ++d)
      r.data.push_back(0.5f * (c[j * dims + d] + c[(j + 1) * dims + d]));
  std::vector<float> bad(dims, 0.5f);
  bad[3] = std::numeric_limits<float>::quiet_NaN();
  r.data.insert(r.data.end(), bad.begin(), bad.end());
  bad[3] = std::numeric_limits<float>::infinity();
  r.data.insert(r.data.end(), bad.begin(), bad.end());
  while (r.data.size() < r.pixels() * dims) r.data.push_back(g(rng));
  for (TextonKernel kernel : fastPathKernels()) {
    std::vector<int> idx;
    std::vector<float> d2;
    dict.nearest(r, 1, idx, d2, kernel);
    ASSERT_EQ(idx.size(), r.pixels());
    EXPECT_EQ(idx[6], 2) << toString(kernel);  // the duplicate's lower index
    EXPECT_EQ(d2[6], 0.0f) << toString(kernel);
    EXPECT_EQ(idx[19], 0) << toString(kernel);  // NaN matches nothing
    EXPECT_EQ(d2[19], std::numeric_limits<float>::infinity()) << toString(kernel);
    for (std::size_t p = 0; p < r.pixels(); ++p) {
      const auto [best, bd] = literalNearestTexton(r, dict, p);
      ASSERT_EQ(idx[p], best) << "pixel " << p << " " << toString(kernel);
      ASSERT_EQ(d2[p], bd) << "pixel " << p << " " << toString(kernel);
    }
  }
}

namespace {

// gaussianBlur as first written: per output pixel, taps summed in order from 0 with mirrored
// source indices (the horizontal pass), then the vertical pass tap by tap.
GrayImage literalGaussianBlur(const GrayImage& image, double sigma) {
  const int r = std::max(1, static_cast<int>(std::ceil(3.0 * sigma)));
  std::vector<float> taps(2 * r + 1);
  double sum = 0.0;
  for (int i = -r; i <= r; ++i)
    sum += taps[i + r] = static_cast<float>(std::exp(-0.5 * i * i / (sigma * sigma)));
  for (auto& t : taps) t = static_cast<float>(t / sum);
  auto reflect = [](int i, int n) {
    if (n == 1) return 0;
    while (i < 0 || i >= n) i = (i < 0) ? -i : 2 * n - 2 - i;
    return i;
  };
  const int w = image.width, h = image.height;
  GrayImage tmp(w, h), out(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      float s = 0.0f;
      for (int k = -r; k <= r; ++k) s += taps[k + r] * image.at(reflect(x + k, w), y);
      tmp.at(x, y) = s;
    }
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      float s = taps[0] * tmp.at(x, reflect(y - r, h));
      for (int k = -r + 1; k <= r; ++k) s += taps[k + r] * tmp.at(x, reflect(y + k, h));
      out.at(x, y) = s;
    }
  return out;
}

}  // namespace

// The row-at-a-time horizontal pass must give the per-pixel sums bit for bit (sizes include
// images narrower than the kernel, whose mirror index loops).
TEST(FastPaths, GaussianBlurEqualsLiteralPerPixelSums) {
  for (auto [w, h, sigma] : {std::tuple{131, 67, 2.0}, std::tuple{500, 40, 0.7},
                             std::tuple{5, 9, 2.0}, std::tuple{1, 6, 1.5}}) {
    const GrayImage img = test::uniformNoise(w, h, 77u + static_cast<std::uint32_t>(w));
    const GrayImage fast = gaussianBlur(img, sigma), ref = literalGaussianBlur(img, sigma);
    ASSERT_EQ(fast.data.size(), ref.data.size());
    std::size_t differ = 0;
    for (std::size_t i = 0; i < ref.data.size(); ++i) differ += fast.data[i] != ref.data[i];
    EXPECT_EQ(differ, 0u) << w << "x" << h << " sigma " << sigma;
  }
}
