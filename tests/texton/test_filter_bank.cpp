// Filter-bank definitions: counts, supports, zero mean, unit L1 norm, MR8 rotation invariance.
#include <pcl_terrain/texton/colour_space.h>
#include <pcl_terrain/texton/feature_classifier.h>
#include <pcl_terrain/texton/filter_bank.h>
#include <pcl_terrain/texton/histogram_distance.h>
#include <pcl_terrain/texton/kernel_map.h>
#include <pcl_terrain/texton/texton_histogram.h>
#include <pcl_terrain/texton/texton_kernel.h>
#include <pcl_terrain/texton/texton_settings.h>
#include <pcl_terrain/texton/view_fusion.h>

#include "support/thrown_message.h"
#include "synthetic_textures.h"

#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <vector>

using namespace pcl_terrain::texton;

// Outside the anonymous namespace: a test fixture's base may not use an internal-linkage type.
struct BankExpectation {
  BankType type;
  int filters, responses, support;
};

class BankDefinition : public ::testing::TestWithParam<BankExpectation> {};

TEST_P(BankDefinition, CountsSupportsZeroMeanUnitL1) {
  const auto e = GetParam();
  const FilterBank bank(e.type);
  EXPECT_EQ(static_cast<int>(bank.kernels().size()), e.filters);
  EXPECT_EQ(bank.responseCount(), e.responses);
  EXPECT_EQ(bank.support(), e.support);
  for (const auto& k : bank.kernels()) {
    EXPECT_EQ(k.width, e.support) << k.name;
    EXPECT_EQ(k.height, e.support) << k.name;
    double sum = 0.0, l1 = 0.0;
    for (float v : k.w) {
      sum += v;
      l1 += std::fabs(v);
    }
    EXPECT_NEAR(sum, 0.0, 1e-5) << k.name;
    EXPECT_NEAR(l1, 1.0, 1e-5) << k.name;
  }
}

INSTANTIATE_TEST_SUITE_P(AllBanks, BankDefinition,
                         ::testing::Values(BankExpectation{BankType::Seed15, 15, 15, 19},
                                           BankExpectation{BankType::LM, 48, 48, 49},
                                           BankExpectation{BankType::Schmid, 13, 13, 49},
                                           BankExpectation{BankType::MR8, 38, 8, 49}));

TEST(FilterBank, NamesRoundTrip) {
  for (BankType t : {BankType::Seed15, BankType::LM, BankType::Schmid, BankType::MR8})
    EXPECT_EQ(pcl_terrain::fromStringOrThrow<BankType>(toString(t)), t);
  EXPECT_THROW(pcl_terrain::fromStringOrThrow<BankType>("gabor"), std::invalid_argument);
}

// Every texton option's names: each value reads back as itself, and an unknown name is refused
// with the list the tools' users see (the texts are the options' documented spellings).
template <typename Enum, typename Parse>
std::string namesRoundTrip(std::initializer_list<Enum> values, Parse parse, const char* bad) {
  for (Enum v : values) EXPECT_EQ(parse(toString(v)), v) << toString(v);
  return pcl_terrain::test::thrownMessage<std::invalid_argument>([&] { parse(bad); });
}

TEST(TextonNames, EveryOptionRoundTripsAndRefusesTheUnknown) {
  EXPECT_EQ(namesRoundTrip({BankType::Seed15, BankType::LM, BankType::Schmid, BankType::MR8},
                           pcl_terrain::fromStringOrThrow<BankType>, "gabor"),
            "unknown filter bank 'gabor' (seed15, lm, schmid, mr8)");
  EXPECT_EQ(namesRoundTrip({ColourSpace::Gray, ColourSpace::Opponent, ColourSpace::Lab},
                           pcl_terrain::fromStringOrThrow<ColourSpace>, "hsv"),
            "unknown colour space 'hsv' (gray, opponent, lab)");
  EXPECT_EQ(namesRoundTrip({Fusion::Average, Fusion::Minimum, Fusion::Subtraction},
                           pcl_terrain::fromStringOrThrow<Fusion>, "max"),
            "unknown fusion 'max' (average, minimum, subtraction)");
  EXPECT_EQ(namesRoundTrip(
                {DistanceType::Euclidean, DistanceType::Intersection, DistanceType::ChiSquared},
                pcl_terrain::fromStringOrThrow<DistanceType>, "l1"),
            "unknown distance 'l1' (euclidean, intersection, chi2)");
  EXPECT_EQ(namesRoundTrip({ClassifierType::NearestNeighbour, ClassifierType::NearestClassMean,
                            ClassifierType::Svm},
                           pcl_terrain::fromStringOrThrow<ClassifierType>, "knn"),
            "unknown classifier 'knn' (nn, ncm, svm)");
  EXPECT_EQ(namesRoundTrip({BinMode::Hard, BinMode::Soft}, pcl_terrain::fromStringOrThrow<BinMode>,
                           "fuzzy"),
            "unknown bin mode 'fuzzy' (hard, soft)");
  EXPECT_EQ(namesRoundTrip({KernelType::Chi2, KernelType::Intersection},
                           pcl_terrain::fromStringOrThrow<KernelType>, "rbf"),
            "unknown kernel 'rbf' (chi2, intersection)");
  // The lists the tools' options accept (CLI::IsMember) are the same tables.
  using Names = std::vector<std::string>;
  EXPECT_EQ(pcl_terrain::enumNames<BankType>(), (Names{"seed15", "lm", "schmid", "mr8"}));
  EXPECT_EQ(pcl_terrain::enumNames<ColourSpace>(), (Names{"gray", "opponent", "lab"}));
  EXPECT_EQ(pcl_terrain::enumNames<Fusion>(), (Names{"average", "minimum", "subtraction"}));
  EXPECT_EQ(pcl_terrain::enumNames<TextonPreset>(), (Names{"default", "gray", "seed"}));
  // --preset reads the same table: each name gives its recipe.
  EXPECT_EQ(TextonSettings::preset(TextonPreset::Gray).textons,
            TextonSettings::grayHistogram().textons);
  EXPECT_EQ(TextonSettings::preset(TextonPreset::Seed).downsample,
            TextonSettings::seedRecipe().downsample);
  EXPECT_EQ(TextonSettings::preset(TextonPreset::Default).colour, TextonSettings().colour);
  EXPECT_NE(TextonSettings::preset(TextonPreset::Seed).downsample, TextonSettings().downsample);
  EXPECT_EQ(pcl_terrain::enumNames<DistanceType>(), (Names{"euclidean", "intersection", "chi2"}));
  EXPECT_EQ(pcl_terrain::enumNames<ClassifierType>(), (Names{"nn", "ncm", "svm"}));
  EXPECT_EQ(pcl_terrain::enumNames<BinMode>(), (Names{"hard", "soft"}));
  EXPECT_EQ(pcl_terrain::enumNames<KernelType>(), (Names{"chi2", "intersection"}));
  EXPECT_STREQ(toString(TextonKernel::Portable), "portable");
  EXPECT_STREQ(toString(TextonKernel::Avx2), "avx2");
}

TEST(FilterBank, EdgeFilterIsOddBarIsEven) {
  const FilterBank bank(BankType::Seed15);
  const Kernel& edge = bank.kernels()[0];  // theta = 0: derivative along y
  const Kernel& bar = bank.kernels()[6];
  for (int dy = -9; dy <= 9; ++dy)
    for (int dx = -9; dx <= 9; ++dx) {
      EXPECT_NEAR(edge.at(dx, dy), -edge.at(-dx, -dy), 1e-7);
      EXPECT_NEAR(bar.at(dx, dy), bar.at(-dx, -dy), 1e-7);
    }
  // theta = 0 differentiates across y: the response to a horizontal step is large, to a vertical
  // one ~0.
  GrayImage h(40, 40), v(40, 40);
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 40; ++x) {
      h.at(x, y) = y < 20 ? 0.0f : 1.0f;
      v.at(x, y) = x < 20 ? 0.0f : 1.0f;
    }
  const auto rh = bank.apply(h, false), rv = bank.apply(v, false);
  const std::size_t p = 20 * 40 + 20;
  EXPECT_GT(std::fabs(rh.pixel(p)[0]), 0.1f);
  EXPECT_LT(std::fabs(rv.pixel(p)[0]), 1e-4f);
}

// The reference notes: MR8 without |edge| is not invariant to a 90 degree rotation (the edge's
// polarity flips for some orientations); with |edge| the 8 responses at corresponding pixels agree.
TEST(FilterBank, Mr8AbsEdgeIsInvariantToQuarterTurn) {
  const GrayImage img = test::blobs(56, 3.0, 7);
  const GrayImage rot = test::rotate90(img);
  const auto maxDiff = [&](bool abs_edge) {
    const FilterBank bank(BankType::MR8, abs_edge);
    const auto a = bank.apply(img, false), b = bank.apply(rot, false);
    float worst = 0.0f;
    for (int y = 0; y < img.height; ++y)
      for (int x = 0; x < img.width; ++x) {
        const float* ra = a.pixel(static_cast<std::size_t>(y) * img.width + x);
        const float* rb = b.pixel(static_cast<std::size_t>(img.width - 1 - x) * rot.width + y);
        for (int d = 0; d < 3; ++d) worst = std::max(worst, std::fabs(ra[d] - rb[d]));
      }
    return worst;
  };
  EXPECT_LT(maxDiff(true), 1e-3f);
  EXPECT_GT(maxDiff(false), 1e-2f);
}

TEST(FilterBank, WeberCompressesLargeResponses) {
  ResponseImage r;
  r.width = 2;
  r.height = 1;
  r.dims = 2;
  r.data = {3.0f, 4.0f, 0.0f, 0.0f};
  weberNormalise(r);
  const double L = 5.0, expect = std::log1p(L / 0.03) / L;
  EXPECT_NEAR(r.data[0], 3.0 * expect, 1e-5);
  EXPECT_NEAR(r.data[1], 4.0 * expect, 1e-5);
  EXPECT_EQ(r.data[2], 0.0f);  // zero vector stays zero instead of dividing by zero
}
