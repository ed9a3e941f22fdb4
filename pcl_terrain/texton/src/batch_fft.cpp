#include <pcl_terrain/texton/batch_fft.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace pcl_terrain::texton {

bool BatchFftPlan::supports(int n) {
  if (n < 1) return false;
  for (int p : {2, 3, 5})
    while (n % p == 0) n /= p;
  return n == 1;
}

BatchFftPlan::BatchFftPlan(int n) : n_(n) {
  if (!supports(n))
    throw std::invalid_argument("BatchFftPlan: length " + std::to_string(n) +
                                " is not >= 1 with prime factors 2, 3, 5 only");
  // Radix 4 first (fewest passes), then the leftovers; any order gives the same transform.
  std::vector<int> radices;
  int r = n;
  while (r % 4 == 0) {
    radices.push_back(4);
    r /= 4;
  }
  for (int p : {2, 3, 5})
    while (r % p == 0) {
      radices.push_back(p);
      r /= p;
    }
  int span = 1;
  for (int radix : radices) {
    stages_.push_back({radix, span, tw_re_.size()});
    // Twiddles in double, rounded once to float.
    for (int k = 0; k < span; ++k)
      for (int q = 1; q < radix; ++q) {
        const double a = 2.0 * M_PI * k * q / (static_cast<double>(span) * radix);
        tw_re_.push_back(static_cast<float>(std::cos(a)));
        tw_im_fwd_.push_back(static_cast<float>(-std::sin(a)));
        tw_im_inv_.push_back(static_cast<float>(std::sin(a)));
      }
    span *= radix;
  }
}

void batchFft(const BatchFftPlan& plan, bool inverse, const BatchFftIo& io, TextonKernel kernel) {
  const int n = plan.size();
  if (io.transforms < 0 || io.in_count < 0 || io.in_count > n || io.out_first < 0 ||
      io.out_count < 0 || io.out_first + io.out_count > n)
    throw std::invalid_argument("batchFft: element range outside the transform of length " +
                                std::to_string(n));
  if (io.in_block % 8 != 0 || io.out_block % 8 != 0 || io.in_block < 0 || io.out_block < 0)
    throw std::invalid_argument("batchFft: blocks must hold a multiple of 8 transforms");
  if (io.transforms == 0) return;
  // Scratch lives here, in the portable translation unit: the AVX2 unit must not instantiate
  // std::vector code the linker could share with portable callers.
  thread_local std::vector<float> scratch;
  switch (resolveTextonKernel(kernel)) {
    case TextonKernel::Avx2:
      scratch.resize(static_cast<std::size_t>(4) * n * 8);
      detail::batchFftAvx2(plan, inverse, io, scratch.data());
      return;
    default:
      scratch.resize(static_cast<std::size_t>(4) * n * 4);
      detail::batchFftPortable(plan, inverse, io, scratch.data());
      return;
  }
}

}  // namespace pcl_terrain::texton
