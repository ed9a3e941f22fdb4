#pragma once
/// \file simd_lanes.h
/// \brief A W-float vector (GCC vector extensions) and its load/store/broadcast, for kernels that
/// are compiled once per instruction set (portable, AVX2) from the same source.
///
/// Everything here has internal linkage: a helper compiled with -mavx2 must never be merged by the
/// linker with the portable translation unit's copy (that could run AVX2 code on a CPU without it).

namespace pcl_terrain::texton {
namespace {

template <int W>
struct Lanes {
  typedef float V __attribute__((vector_size(4 * W)));
  typedef int I __attribute__((vector_size(4 * W)));

  __attribute__((always_inline)) static inline V load(const float* p) {
    V v;
    __builtin_memcpy(&v, p, sizeof v);
    return v;
  }
  __attribute__((always_inline)) static inline void store(float* p, V v) { __builtin_memcpy(p, &v, sizeof v); }
  __attribute__((always_inline)) static inline V splat(float s) { return V{} + s; }
};

}  // namespace
}  // namespace pcl_terrain::texton
