#pragma once
/// \file nearest_kernel.h
/// \brief Exact nearest texton for every pixel, W pixels per vector (lanes = pixels), templated on
/// W and included by one translation unit per instruction set. Internal linkage throughout.
///
/// Screen, then verify, so the result equals the literal brute force bit for bit:
/// (1) screen every texton by a_j = |c_j|^2 - 2 x.c_j (|x - c_j|^2 minus |x|^2: one multiply-add
///     per dimension, fused on AVX2+FMA, instead of a subtract, a multiply and an add), keeping
///     each lane's smallest and second smallest a_j;
/// (2) if the gap between them exceeds the rounding bound M below, the smallest is the brute
///     force's winner: its distance is then summed exactly as the brute force does, (x_d - c_d)^2
///     in dimension order;
/// (3) otherwise (near ties, non-finite input) that pixel runs the literal brute force.
/// Bound: |a^_j - a_j| <= delta = (D + 3.1) u (|x|^2 + max|c|^2) and the brute force's own rounding
/// |d^_j - d_j| <= eta = 2 (D + 3.1) u (|x|^2 + max|c|^2) (u = 2^-24, D dims); a gap above
/// 2 delta + 2 eta makes the screened winner's d^ strictly the smallest. M = 16 (D + 4) u (...) >
/// that.

#include "simd_lanes.h"

namespace pcl_terrain::texton {
namespace {

template <int W>
struct NearestKernel {
  using L = Lanes<W>;
  using V = typename L::V;
  using I = typename L::I;

  // The brute force's distance for one lane: (x_d - c_d)^2 summed in dimension order.
  static float distance(const float* x, int lane, const float* c, int dims) {
    float acc = 0.0f;
    for (int d = 0; d < dims; ++d) {
      const float t = x[d * W + lane] - c[d];
      acc += t * t;
    }
    return acc;
  }

  // The literal brute force for one lane (ties to the lower index; NaN matches nothing: texton 0 at
  // infinity, as the plain loop gave).
  static void bruteForce(const float* x, int lane, const float* centres, int k, int dims,
                         int& index, float& d2) {
    index = 0;
    d2 = __builtin_inff();
    for (int j = 0; j < k; ++j) {
      const float s = distance(x, lane, centres + static_cast<long>(j) * dims, dims);
      if (s < d2) {
        d2 = s;
        index = j;
      }
    }
  }

  __attribute__((always_inline)) static inline V vmin(V a, V b) { return a < b ? a : b; }

  // Per lane: the smallest screened value, the second smallest, the index of the smallest.
  struct Screen {
    V best, second;
    I best_j;
  };

  // The smallest two of a and b's four values; ties keep a's index (a holds the lower indices).
  __attribute__((always_inline)) static inline Screen merge(const Screen& a, const Screen& b) {
    const I closer = b.best < a.best;
    return {closer ? b.best : a.best, closer ? vmin(a.best, b.second) : vmin(a.second, b.best),
            closer ? b.best_j : a.best_j};
  }

  __attribute__((always_inline)) static inline Screen pair(V a0, V a1, int j) {
    const I closer = a1 < a0;
    return {closer ? a1 : a0, closer ? a0 : a1, closer ? I{} + (j + 1) : I{} + j};
  }

  __attribute__((always_inline)) static inline void screen(V a, int j, V& best, V& second,
                                                           I& best_j) {
    const I closer = a < best;
    second = closer ? best : (a < second ? a : second);
    best = closer ? a : best;
    best_j = closer ? I{} + j : best_j;
  }

  // responses: n pixels x dims (pixel-major); centres: k x dims; scratch: dims * W + k floats.
  static void run(const float* responses, long n, int dims, const float* centres, int k,
                  int* indices, float* squared_distances, float* scratch) {
    // MR8's 8 dimensions fixed at compile time: the dimension loops unroll and the pixel block
    // stays in registers.
    if (dims == 8)
      runDims<8>(responses, n, dims, centres, k, indices, squared_distances, scratch);
    else
      runDims<0>(responses, n, dims, centres, k, indices, squared_distances, scratch);
  }

  template <int DIMS>
  static void runDims(const float* responses, long n, int dims_runtime, const float* centres, int k,
                      int* indices, float* squared_distances, float* scratch) {
    const int dims = DIMS > 0 ? DIMS : dims_runtime;
    float* x = scratch;
    float* cc = scratch + dims * W;
    float cc_max = 0.0f;
    for (int j = 0; j < k; ++j) {
      const float* c = centres + static_cast<long>(j) * dims;
      double s = 0.0;
      for (int d = 0; d < dims; ++d) s += static_cast<double>(c[d]) * c[d];
      cc[j] = static_cast<float>(s);
      cc_max = cc[j] > cc_max ? cc[j] : cc_max;
    }
    const float margin_factor = 16.0f * static_cast<float>(dims + 4) * 5.9604645e-8f;
    const V two = L::splat(2.0f);
    for (long p0 = 0; p0 < n; p0 += W) {
      const int lanes = n - p0 < W ? static_cast<int>(n - p0) : W;
      for (int l = 0; l < W; ++l) {
        const float* src = responses + (p0 + (l < lanes ? l : lanes - 1)) *
                                           dims;  // tail lanes repeat the last pixel
        for (int d = 0; d < dims; ++d) x[d * W + l] = src[d];
      }
      V xx{};
      for (int d = 0; d < dims; ++d) {
        const V xd = L::load(x + d * W);
        xx += xd * xd;
      }
      V best = L::splat(__builtin_inff()), second = best;
      I best_j{};
      // Four textons at a time: four independent accumulator chains.
      int j = 0;
      for (; j + 4 <= k; j += 4) {
        const float* c0 = centres + static_cast<long>(j) * dims;
        const float *c1 = c0 + dims, *c2 = c1 + dims, *c3 = c2 + dims;
        V s0{}, s1{}, s2{}, s3{};
        for (int d = 0; d < dims; ++d) {
          const V xd = L::load(x + d * W);
          s0 = L::fma(xd, L::splat(c0[d]), s0);
          s1 = L::fma(xd, L::splat(c1[d]), s1);
          s2 = L::fma(xd, L::splat(c2[d]), s2);
          s3 = L::fma(xd, L::splat(c3[d]), s3);
        }
        // The four textons' smallest two first, then one step of the running (serial) minimum.
        const Screen q =
            merge(pair(L::fma(-two, s0, L::splat(cc[j])), L::fma(-two, s1, L::splat(cc[j + 1])), j),
                  pair(L::fma(-two, s2, L::splat(cc[j + 2])), L::fma(-two, s3, L::splat(cc[j + 3])),
                       j + 2));
        const Screen t = merge({best, second, best_j}, q);
        best = t.best;
        second = t.second;
        best_j = t.best_j;
      }
      for (; j < k; ++j) {
        const float* c = centres + static_cast<long>(j) * dims;
        V s{};
        for (int d = 0; d < dims; ++d) s = L::fma(L::load(x + d * W), L::splat(c[d]), s);
        screen(L::fma(-two, s, L::splat(cc[j])), j, best, second, best_j);
      }
      float b[W], s2[W], xx_l[W];
      int bj[W];
      __builtin_memcpy(b, &best, sizeof b);
      __builtin_memcpy(s2, &second, sizeof s2);
      __builtin_memcpy(xx_l, &xx, sizeof xx_l);
      __builtin_memcpy(bj, &best_j, sizeof bj);
      for (int l = 0; l < lanes; ++l) {
        const float margin = margin_factor * (xx_l[l] * 1.01f + cc_max);
        if (s2[l] - b[l] > margin) {  // false for NaN / infinite inputs too
          indices[p0 + l] = bj[l];
          squared_distances[p0 + l] =
              distance(x, l, centres + static_cast<long>(bj[l]) * dims, dims);
        } else {
          bruteForce(x, l, centres, k, dims, indices[p0 + l], squared_distances[p0 + l]);
        }
      }
    }
  }
};

}  // namespace
}  // namespace pcl_terrain::texton
