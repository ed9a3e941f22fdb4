#pragma once
/// \file convolution_kernel.h
/// \brief ConvolutionPlan's loops with the accumulators in registers, W pixels per vector,
/// templated on W and included by one translation unit per instruction set. Internal linkage.
///
/// Why: the plain loops add one tap at a time into the whole output image (one pass over memory
/// per tap, 100-200 taps per filter). Here each group of 8 W output pixels sums all its taps in
/// registers and is stored once. The taps are added in the same order, starting from the same
/// value, as in the plain loops: the portable kernel is bit-identical to them; the AVX2 kernel
/// fuses each multiply-add (FMA, one rounding instead of two: twice the taps per cycle), so it
/// differs from them by rounding only (tested: within 1e-5 of max |input|). The scalar tail
/// (widths that are not a multiple of W) stays unfused.

#include "simd_kernels.h"
#include "simd_lanes.h"

namespace pcl_terrain::texton {
namespace {

template <int W>
struct ConvolutionKernel {
  using L = Lanes<W>;
  using V = typename L::V;

  // NA accumulators of W pixels each, x in [x0, x0 + NA W): NA independent multiply-add chains
  // (8 keep both FMA pipes busy through the 4-cycle latency; 1 would use a quarter of one).
  template <int NA>
  __attribute__((always_inline)) static inline void block(const float* src, long step,
                                                          const float* k, int n_taps,
                                                          bool skip_zero, const float* init,
                                                          float* out, int x0) {
    V a[NA];
    for (int i = 0; i < NA; ++i) a[i] = init ? L::load(init + x0 + i * W) : V{};
    const float* s = src + x0;
    for (int t = 0; t < n_taps; ++t, s += step) {
      const float kv = k[t];
      if (skip_zero && kv == 0.0f) continue;
      const V kvv = L::splat(kv);
      for (int i = 0; i < NA; ++i) a[i] = L::fma(L::load(s + i * W), kvv, a[i]);
    }
    for (int i = 0; i < NA; ++i) L::store(out + x0 + i * W, a[i]);
  }

  // out[x] = init[x] + sum_t k[t] * src[x + t * step] for x in [0, count): init may be null (zero).
  // k[t] == 0 taps are skipped when skip_zero (the dense loop did; the separable ones did not).
  static void taps(const float* src, long step, const float* k, int n_taps, bool skip_zero,
                   const float* init, float* out, int count) {
    int x = 0;
    for (; x + 8 * W <= count; x += 8 * W) block<8>(src, step, k, n_taps, skip_zero, init, out, x);
    for (; x + 4 * W <= count; x += 4 * W) block<4>(src, step, k, n_taps, skip_zero, init, out, x);
    for (; x + W <= count; x += W) block<1>(src, step, k, n_taps, skip_zero, init, out, x);
    for (; x < count; ++x) {
      float a = init ? init[x] : 0.0f;
      const float* s = src + x;
      for (int t = 0; t < n_taps; ++t, s += step) {
        const float kv = k[t];
        if (skip_zero && kv == 0.0f) continue;
        a += *s * kv;
      }
      out[x] = a;
    }
  }

  static void run(const detail::PlanTaps& plan, const float* padded, int pw, int width, int height,
                  float* tmp, float* out) {
    if (!plan.separable) {
      // Dense: row by row of the kernel, each row a run of taps along x; rows accumulate in out.
      for (int y = 0; y < height; ++y) {
        float* o = out + static_cast<long>(y) * width;
        for (int ky = 0; ky < plan.height; ++ky) {
          const float* src = padded + static_cast<long>(y + ky) * pw;
          taps(src, 1, plan.dense + static_cast<long>(ky) * plan.width, plan.width, true,
               ky == 0 ? nullptr : o, o, width);
        }
      }
      return;
    }
    const int ph = height + plan.height - 1;
    for (int t = 0; t < plan.terms; ++t) {
      for (int y = 0; y < ph; ++y)
        taps(padded + static_cast<long>(y) * pw, 1, plan.rows[t], plan.width, false, nullptr,
             tmp + static_cast<long>(y) * width, width);
      for (int y = 0; y < height; ++y) {
        float* o = out + static_cast<long>(y) * width;
        taps(tmp + static_cast<long>(y) * width, width, plan.cols[t], plan.height, false,
             t == 0 ? nullptr : o, o, width);
      }
    }
  }
};

}  // namespace
}  // namespace pcl_terrain::texton
