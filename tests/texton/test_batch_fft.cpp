// The batched Stockham FFT against a literal double-precision DFT, on lengths with every radix
// (including odd and prime lengths 3 and 5), transform counts that are not multiples of the
// vector width, strided / transposed / cropped / zero-padded layouts, and both kernels.
#include <pcl_terrain/texton/batch_fft.h>

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <random>
#include <stdexcept>

using namespace pcl_terrain::texton;

namespace batch_fft_test {

// X[k] = sum_i x[i] exp(sign 2 pi i k / n), in double.
std::vector<std::complex<double>> batchFftLiteralDft(const std::vector<std::complex<double>>& x,
                                                     int sign) {
  const int n = static_cast<int>(x.size());
  std::vector<std::complex<double>> out(n);
  for (int k = 0; k < n; ++k)
    for (int i = 0; i < n; ++i)
      out[k] += x[i] * std::polar(1.0, sign * 2.0 * M_PI * (static_cast<long>(i) * k % n) / n);
  return out;
}

std::vector<TextonKernel> batchFftKernels() {
  std::vector<TextonKernel> k{TextonKernel::Portable};
  if (textonKernelSupported(TextonKernel::Avx2)) k.push_back(TextonKernel::Avx2);
  return k;
}

}  // namespace batch_fft_test

using batch_fft_test::batchFftKernels;
using batch_fft_test::batchFftLiteralDft;

TEST(BatchFft, PlanRefusesLengthsWithLargePrimeFactors) {
  EXPECT_TRUE(BatchFftPlan::supports(576));
  EXPECT_TRUE(BatchFftPlan::supports(1));
  EXPECT_FALSE(BatchFftPlan::supports(7));
  EXPECT_FALSE(BatchFftPlan::supports(0));
  try {
    BatchFftPlan p(14);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("14"), std::string::npos) << e.what();
  }
}

// Elements contiguous per transform (in_elem = 1), transforms strided: the transposing read.
// Error bound: float FFT rounding grows like log n; 2e-6 of the input's L2 norm per element.
TEST(BatchFft, MatchesLiteralDftForEveryRadixAndBothDirections) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  for (int n : {1, 2, 3, 4, 5, 8, 9, 12, 15, 25, 30, 45, 64, 90, 96, 100, 576}) {
    const BatchFftPlan plan(n);
    for (int transforms : n > 100 ? std::vector<int>{9} : std::vector<int>{1, 3, 4, 7, 8, 9, 13}) {
      std::vector<float> re(static_cast<std::size_t>(n) * transforms), im(re.size());
      for (auto& v : re) v = u(rng);
      for (auto& v : im) v = u(rng);
      for (bool inverse : {false, true})
        for (TextonKernel k : batchFftKernels()) {
          std::vector<float> ore(re.size(), -7.0f), oim(re.size(), -7.0f);
          BatchFftIo io = BatchFftIo::reading(transforms, re.data(), im.data(), n, 1, n);
          io.writing(ore.data(), oim.data(), n, 1, 0, n);
          batchFft(plan, inverse, io, k);
          for (int t = 0; t < transforms; ++t) {
            std::vector<std::complex<double>> x(n);
            double norm = 0.0;
            for (int i = 0; i < n; ++i) {
              x[i] = {re[t * n + i], im[t * n + i]};
              norm += std::norm(x[i]);
            }
            const auto want = batchFftLiteralDft(x, inverse ? 1 : -1);
            const double tol = 2e-6 * std::sqrt(norm) + 1e-7;
            for (int i = 0; i < n; ++i) {
              ASSERT_NEAR(ore[t * n + i], want[i].real(), tol)
                  << "n " << n << " t " << t << " i " << i << " " << toString(k);
              ASSERT_NEAR(oim[t * n + i], want[i].imag(), tol)
                  << "n " << n << " t " << t << " i " << i << " " << toString(k);
            }
          }
        }
    }
  }
}

// Transforms contiguous (lanes, the vector path), real input zero-padded beyond in_count, the
// pointwise factor applied on read, and only a cropped element range written with its own stride.
TEST(BatchFft, PaddedRealInputWithFactorAndCroppedOutput) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  for (int n : {45, 48, 50}) {
    const BatchFftPlan plan(n);
    const int transforms = 11, used = n - 7, first = 3, count = n - 10;
    std::vector<float> re(static_cast<std::size_t>(used) * transforms), mre(re.size()),
        mim(re.size());
    for (auto* v : {&re, &mre, &mim})
      for (auto& x : *v) x = u(rng);
    std::vector<std::vector<float>> results;
    for (TextonKernel k : batchFftKernels()) {
      std::vector<float> ore(static_cast<std::size_t>(count) * transforms, -7.0f);
      BatchFftIo io = BatchFftIo::reading(transforms, re.data(), nullptr, 1, transforms, used);
      io.mul_re = mre.data();
      io.mul_im = mim.data();
      io.writing(ore.data(), nullptr, 1, transforms, first, count);
      batchFft(plan, true, io, k);
      for (int t = 0; t < transforms; ++t) {
        std::vector<std::complex<double>> x(n);
        double norm = 0.0;
        for (int i = 0; i < used; ++i) {
          const std::size_t o = static_cast<std::size_t>(i) * transforms + t;
          x[i] = std::complex<double>(re[o]) * std::complex<double>(mre[o], mim[o]);
          norm += std::norm(x[i]);
        }
        const auto want = batchFftLiteralDft(x, 1);
        for (int i = 0; i < count; ++i)
          ASSERT_NEAR(ore[static_cast<std::size_t>(i) * transforms + t], want[first + i].real(),
                      2e-6 * std::sqrt(norm))
              << "n " << n << " t " << t << " i " << i << " " << toString(k);
      }
      results.push_back(ore);
    }
    // Lanes are independent and the arithmetic is spelled out: every kernel gives the same bits.
    for (const auto& r : results) EXPECT_EQ(r, results.front()) << "n " << n;
  }
}

TEST(BatchFft, RefusesElementRangesOutsideTheTransform) {
  const BatchFftPlan plan(8);
  std::vector<float> buf(64);
  BatchFftIo io = BatchFftIo::reading(1, buf.data(), nullptr, 8, 1, 9);
  io.writing(buf.data() + 32, nullptr, 8, 1, 0, 8);
  EXPECT_THROW(batchFft(plan, false, io), std::invalid_argument);
  io.in_count = 8;
  io.out_first = 1;
  EXPECT_THROW(batchFft(plan, false, io), std::invalid_argument);
}

// Blocked layouts ([t / 8][i][t % 8], the spectra's) read and write the same numbers as the plain
// element-major layout [i][t], for a transform count that leaves the last block partial.
TEST(BatchFft, BlockedLayoutsMatchThePlainOnes) {
  std::mt19937 rng(23);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  const int n = 12, transforms = 20, blocks = 3;
  std::vector<float> re(static_cast<std::size_t>(n) * transforms), im(re.size());
  for (auto& v : re) v = u(rng);
  for (auto& v : im) v = u(rng);
  std::vector<float> bre(static_cast<std::size_t>(blocks) * 8 * n, 0.0f), bim(bre.size(), 0.0f);
  for (int t = 0; t < transforms; ++t)
    for (int i = 0; i < n; ++i) {
      bre[(t / 8) * 8 * n + i * 8 + t % 8] = re[i * transforms + t];
      bim[(t / 8) * 8 * n + i * 8 + t % 8] = im[i * transforms + t];
    }
  const BatchFftPlan plan(n);
  for (TextonKernel k : batchFftKernels()) {
    std::vector<float> pre(re.size(), -7.0f), pim(re.size(), -7.0f);
    BatchFftIo plain = BatchFftIo::reading(transforms, re.data(), im.data(), 1, transforms, n);
    plain.writing(pre.data(), pim.data(), 1, transforms, 0, n);
    batchFft(plan, false, plain, k);
    // Blocked in, plain out.
    std::vector<float> qre(re.size(), -7.0f), qim(re.size(), -7.0f);
    BatchFftIo in = BatchFftIo::reading(transforms, bre.data(), bim.data(), 1, 8, n);
    in.in_block = 8;
    in.in_block_stride = 8 * n;
    in.writing(qre.data(), qim.data(), 1, transforms, 0, n);
    batchFft(plan, false, in, k);
    EXPECT_EQ(qre, pre) << toString(k);
    EXPECT_EQ(qim, pim) << toString(k);
    // Plain in, blocked out.
    std::vector<float> ore(bre.size(), -7.0f), oim(bre.size(), -7.0f);
    BatchFftIo out = BatchFftIo::reading(transforms, re.data(), im.data(), 1, transforms, n);
    out.writing(ore.data(), oim.data(), 1, 8, 0, n);
    out.out_block = 8;
    out.out_block_stride = 8 * n;
    batchFft(plan, false, out, k);
    for (int t = 0; t < transforms; ++t)
      for (int i = 0; i < n; ++i) {
        ASSERT_EQ(ore[(t / 8) * 8 * n + i * 8 + t % 8], pre[i * transforms + t])
            << "t " << t << " i " << i;
        ASSERT_EQ(oim[(t / 8) * 8 * n + i * 8 + t % 8], pim[i * transforms + t])
            << "t " << t << " i " << i;
      }
    EXPECT_EQ(ore[2 * 8 * n + 5], -7.0f) << "padding lanes of the last block are not written";
  }
  BatchFftIo bad = BatchFftIo::reading(transforms, re.data(), im.data(), 1, transforms, n);
  bad.writing(bre.data(), bim.data(), 1, 4, 0, n);
  bad.out_block = 4;
  bad.out_block_stride = 4 * n;
  EXPECT_THROW(batchFft(plan, false, bad), std::invalid_argument);
}
