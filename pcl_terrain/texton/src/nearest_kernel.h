#pragma once
/// \file nearest_kernel.h
/// \brief Exact nearest texton for every pixel, W pixels per vector (lanes = pixels), templated on
/// W and included by one translation unit per instruction set. Internal linkage throughout.
///
/// Exact pruning, no approximation: (1) each lane starts from the texton its lane chose in the
/// previous block (neighbouring pixels usually share textons), so the running minimum is tight
/// from the start; (2) after the first half of the dimensions, a texton whose partial sum already
/// exceeds every lane's minimum is skipped. Partial sums of non-negative float terms never exceed
/// the full sum (rounding is monotone), so nothing that could win is skipped. Every distance that
/// is kept is summed in dimension order, as the brute force did; ties go to the lower index.

#include "simd_lanes.h"

namespace pcl_terrain::texton {
namespace {

template <int W>
struct NearestKernel {
  using L = Lanes<W>;
  using V = typename L::V;
  using I = typename L::I;

  __attribute__((always_inline)) static inline bool allTrue(I m) {
#if defined(__x86_64__) || defined(__i386__)
    if constexpr (W == 8) return __builtin_ia32_movmskps256(reinterpret_cast<V>(m)) == 0xff;
    else return __builtin_ia32_movmskps(reinterpret_cast<V>(m)) == 0xf;
#else
    for (int l = 0; l < W; ++l)
      if (!m[l]) return false;
    return true;
#endif
  }

  static float distance(const float* x, int lane, const float* c, int dims) {
    float acc = 0.0f;
    for (int d = 0; d < dims; ++d) {
      const float t = x[d * W + lane] - c[d];
      acc += t * t;
    }
    return acc;
  }

  // responses: n pixels x dims (pixel-major); centres: k x dims; x: dims * W floats of scratch.
  static void run(const float* responses, long n, int dims, const float* centres, int k, int* indices,
                  float* squared_distances, float* x) {
    const int half = dims / 2;
    int guess[W];
    for (int l = 0; l < W; ++l) guess[l] = 0;
    for (long p0 = 0; p0 < n; p0 += W) {
      const int lanes = n - p0 < W ? static_cast<int>(n - p0) : W;
      for (int l = 0; l < W; ++l) {
        const float* src = responses + (p0 + (l < lanes ? l : lanes - 1)) * dims;  // tail lanes repeat the last pixel
        for (int d = 0; d < dims; ++d) x[d * W + l] = src[d];
      }
      float best0[W];
      int best_j0[W];
      for (int l = 0; l < W; ++l) {
        best_j0[l] = guess[l];
        best0[l] = distance(x, l, centres + static_cast<long>(guess[l]) * dims, dims);
      }
      V best;
      I best_j;
      __builtin_memcpy(&best, best0, sizeof best);
      __builtin_memcpy(&best_j, best_j0, sizeof best_j);
      const float* c = centres;
      for (int j = 0; j < k; ++j, c += dims) {
        V acc{};
        for (int d = 0; d < half; ++d) {
          const V t = L::load(x + d * W) - c[d];
          acc += t * t;
        }
        if (allTrue(acc > best)) continue;
        for (int d = half; d < dims; ++d) {
          const V t = L::load(x + d * W) - c[d];
          acc += t * t;
        }
        const I jv = I{} + j;
        const I closer = (acc < best) | ((acc == best) & (jv < best_j));
        best = closer ? acc : best;
        best_j = closer ? jv : best_j;
      }
      __builtin_memcpy(best0, &best, sizeof best);
      __builtin_memcpy(best_j0, &best_j, sizeof best_j);
      for (int l = 0; l < lanes; ++l) {
        // A non-finite response matches nothing: texton 0 at infinity, as the plain loop gave.
        const bool nan = !(best0[l] == best0[l]);
        indices[p0 + l] = nan ? 0 : best_j0[l];
        squared_distances[p0 + l] = nan ? __builtin_inff() : best0[l];
      }
      for (int l = 0; l < W; ++l) guess[l] = best0[l] == best0[l] ? best_j0[l] : 0;
    }
  }
};

}  // namespace
}  // namespace pcl_terrain::texton
