#pragma once
/// \file simd_lanes.h
/// \brief A W-float vector (GCC vector extensions) and its load/store/broadcast, for kernels that
/// are compiled once per instruction set (portable, AVX2) from the same source.
///
/// Everything here has internal linkage: a helper compiled with -mavx2 must never be merged by the
/// linker with the portable translation unit's copy (that could run AVX2 code on a CPU without it).

namespace pcl_terrain::texton {
namespace {

typedef float Float8 __attribute__((vector_size(32)));
typedef float Float4 __attribute__((vector_size(16)));

template <int W>
struct Lanes {
  typedef float V __attribute__((vector_size(4 * W)));
  typedef int I __attribute__((vector_size(4 * W)));

  __attribute__((always_inline)) static inline V load(const float* p) {
    V v;
    __builtin_memcpy(&v, p, sizeof v);
    return v;
  }
  __attribute__((always_inline)) static inline void store(float* p, V v) {
    __builtin_memcpy(p, &v, sizeof v);
  }
  // s - 0, not 0 + s: x - (+0) == x for every x (so it folds to a bare broadcast), whereas 0 + s
  // must turn -0 into +0 and costs a scalar add before every broadcast.
  __attribute__((always_inline)) static inline V splat(float s) { return s - V{}; }
  /// a * b + c: one fused rounding where the unit is compiled with FMA (the AVX2 kernels), else
  /// two. Only for code whose result is verified exactly afterwards (the nearest-texton screen):
  /// everything else must round the same in every kernel.
  template <class T>
  __attribute__((always_inline)) static inline T fma(T a, T b, T c) {
#if defined(__FMA__)
    if constexpr (sizeof(T) == 32)
      return (T)__builtin_ia32_vfmaddps256((Float8)a, (Float8)b, (Float8)c);
    if constexpr (sizeof(T) == 16)
      return (T)__builtin_ia32_vfmaddps((Float4)a, (Float4)b, (Float4)c);
#endif
    return a * b + c;
  }
};

}  // namespace
}  // namespace pcl_terrain::texton
