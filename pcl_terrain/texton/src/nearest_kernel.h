#pragma once
/// \file nearest_kernel.h
/// \brief Exact nearest texton for every pixel, W pixels per vector (lanes = pixels), templated on
/// W and included by one translation unit per instruction set. Internal linkage throughout.
///
/// Exact pruning, no approximation: (1) each lane starts from the texton its lane chose in the
/// previous block (neighbouring pixels usually share textons), so the running minimum is tight
/// from the start; (2) after the first half of the dimensions, a group of four textons whose partial sums
/// already exceed every lane's minimum is skipped. Partial sums of non-negative float terms never exceed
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

  // Takes texton j where it is closer, or as close with a lower index (ties go to the lower index).
  __attribute__((always_inline)) static inline void update(V acc, int j, V& best, I& best_j) {
    const I jv = I{} + j;
    const I closer = (acc < best) | ((acc == best) & (jv < best_j));
    best = closer ? acc : best;
    best_j = closer ? jv : best_j;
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
      // Four textons at a time: four independent accumulator chains (one chain alone waits on
      // the add latency every dimension); each distance is still summed in dimension order.
      int j = 0;
      for (; j + 4 <= k; j += 4) {
        const float* c0 = centres + static_cast<long>(j) * dims;
        const float *c1 = c0 + dims, *c2 = c1 + dims, *c3 = c2 + dims;
        V a0{}, a1{}, a2{}, a3{};
        for (int d = 0; d < half; ++d) {
          const V xd = L::load(x + d * W);
          const V t0 = xd - c0[d], t1 = xd - c1[d], t2 = xd - c2[d], t3 = xd - c3[d];
          a0 += t0 * t0;
          a1 += t1 * t1;
          a2 += t2 * t2;
          a3 += t3 * t3;
        }
        if (allTrue((a0 > best) & (a1 > best) & (a2 > best) & (a3 > best))) continue;
        for (int d = half; d < dims; ++d) {
          const V xd = L::load(x + d * W);
          const V t0 = xd - c0[d], t1 = xd - c1[d], t2 = xd - c2[d], t3 = xd - c3[d];
          a0 += t0 * t0;
          a1 += t1 * t1;
          a2 += t2 * t2;
          a3 += t3 * t3;
        }
        update(a0, j, best, best_j);
        update(a1, j + 1, best, best_j);
        update(a2, j + 2, best, best_j);
        update(a3, j + 3, best, best_j);
      }
      for (; j < k; ++j) {
        const float* c = centres + static_cast<long>(j) * dims;
        V acc{};
        for (int d = 0; d < dims; ++d) {
          const V t = L::load(x + d * W) - c[d];
          acc += t * t;
        }
        update(acc, j, best, best_j);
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
