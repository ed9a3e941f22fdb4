// The fast ConvolutionPlan (crop + separable terms) against the literal 2-D correlation.
#include <pcl_terrain/texton/convolution.h>
#include <pcl_terrain/texton/fft_correlation.h>
#include <pcl_terrain/texton/filter_bank.h>

#include "synthetic_textures.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace pcl_terrain::texton;

namespace {

float maxAbsDiff(const GrayImage& a, const GrayImage& b) {
  float m = 0.0f;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, std::fabs(a.data[i] - b.data[i]));
  return m;
}

}  // namespace

TEST(Convolution, PlanMatchesDirectForEveryBankFilterKind) {
  // Non-square image smaller than the 49 px support: exercises repeated mirroring too.
  const std::uint32_t seed = 11;
  const GrayImage img = test::uniformNoise(37, 29, seed);
  for (BankType t : {BankType::Seed15, BankType::LM, BankType::Schmid, BankType::MR8}) {
    const FilterBank bank(t);
    const auto& ks = bank.kernels();
    // A sample of each bank's kinds (first/last oriented, isotropic) keeps the literal reference
    // fast.
    for (std::size_t i :
         {std::size_t{0}, std::size_t{1}, std::size_t{7}, ks.size() - 2, ks.size() - 1}) {
      const ConvolutionPlan plan(ks[i]);
      // Bound of the plan: (crop 1e-5 + rank 1e-4) * sum|k| (= 1) * max|in| (= 1).
      EXPECT_LT(maxAbsDiff(plan.apply(img), correlateDirect(img, ks[i])), 1.2e-4f)
          << toString(t) << " " << ks[i].name << " seed " << seed;
    }
  }
}

TEST(Convolution, GaussianIsSeparableAndSmallEdgeIsCropped) {
  // A Gaussian minus its mean is at most rank 2 (outer product minus a constant); the constant
  // pedestal spans the whole support, so nothing can be cropped.
  const ConvolutionPlan pg(gaussianKernel(49, 2.0));
  EXPECT_GE(pg.rank(), 1);
  EXPECT_LE(pg.rank(), 2);
  EXPECT_EQ(pg.width(), 49);
  // A sigma-1 edge is odd (zero mean without a pedestal): its 49 px support shrinks a lot.
  const ConvolutionPlan pe(orientedKernel(49, 1.0, 1, 0.0));
  EXPECT_LE(pe.width(), 31);
  EXPECT_LE(pe.height(), 31);
}

TEST(Convolution, AsymmetricKernelIsCorrelationNotConvolution) {
  Kernel k;
  k.width = 3;
  k.height = 1;
  k.w = {0.0f, 0.0f, 1.0f};  // picks the right neighbour: out(x) = in(x + 1)
  GrayImage img(5, 1);
  for (int x = 0; x < 5; ++x) img.at(x, 0) = static_cast<float>(x);
  const GrayImage out = correlateDirect(img, k);
  EXPECT_FLOAT_EQ(out.at(0, 0), 1.0f);
  EXPECT_FLOAT_EQ(out.at(4, 0), 3.0f);  // mirrored border without repeating the edge pixel
  const GrayImage fast = ConvolutionPlan(k, 0.0, 0.0).apply(img);
  for (int x = 0; x < 5; ++x) EXPECT_FLOAT_EQ(fast.at(x, 0), out.at(x, 0));
}

TEST(Convolution, FftMatchesDirectIncludingOddSizesAndPairs) {
  const GrayImage img = test::uniformNoise(37, 29, 12);  // smaller than the 49 px support
  const Kernel a = orientedKernel(49, 4.0, 1, M_PI / 6),
               b = orientedKernel(49, 2.0, 2, 2 * M_PI / 3);
  const FftCorrelator corr(img, 24);
  GrayImage oa, ob, oc;
  corr.correlatePair(a, &b, oa, &ob);
  corr.correlatePair(a, nullptr, oc, nullptr);
  EXPECT_LT(maxAbsDiff(oa, correlateDirect(img, a)), 1e-5f);
  EXPECT_LT(maxAbsDiff(ob, correlateDirect(img, b)), 1e-5f);
  EXPECT_LT(maxAbsDiff(oc, correlateDirect(img, a)), 1e-5f);
  EXPECT_EQ(FftCorrelator::fastSize(85), 90);
  EXPECT_EQ(FftCorrelator::fastSize(548), 576);
}

TEST(Convolution, BankOutputsMatchDirectWhicheverPathIsUsed) {
  const GrayImage img = test::uniformNoise(40, 33, 13);
  const FilterBank bank(BankType::MR8);
  const auto outs = bank.filterAll(img);
  for (std::size_t i : {std::size_t{0}, std::size_t{9}, std::size_t{30}, std::size_t{37}})
    EXPECT_LT(maxAbsDiff(outs[i], correlateDirect(img, bank.kernels()[i])), 1.2e-4f)
        << bank.kernels()[i].name;
}
