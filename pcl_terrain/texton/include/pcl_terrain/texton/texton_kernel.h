#pragma once
/// \file texton_kernel.h
/// \brief Which SIMD implementation the texton module's hot loops (batched FFT, nearest texton)
/// use, chosen at run time by CPU feature (the library itself is built without -march flags).

#include <pcl_terrain/common/enum_names.h>

namespace pcl_terrain::texton {

/// \brief Implementation of the batched FFT and the nearest-texton search.
///
/// Every kernel does the same float operations in the same order on each lane (the project builds
/// with -ffp-contract=off), so Portable and Avx2 give bit-identical results; they differ only in
/// how many independent transforms / pixels one instruction handles (4 or 8). The one fused
/// multiply-add (the nearest-texton screen, AVX2+FMA) is re-checked exactly, so its results match
/// too.
enum class TextonKernel {
  Auto,      ///< the fastest one this CPU supports
  Portable,  ///< GCC vector extensions at the baseline ISA (SSE2 on x86-64), 4 lanes
  Avx2       ///< the same code compiled for AVX2 and FMA, 8 lanes
};

/// \brief The names of the texton kernels (--kernel of pcl_terrain_texton).
constexpr auto enumNameTable(TextonKernel) {
  return makeEnumNames<TextonKernel>("texton kernel", "auto", {"auto", "portable", "avx2"});
}
/// \brief True if this CPU can run k (Auto and Portable always can).
bool textonKernelSupported(TextonKernel k);
/// \brief What Auto means here; an unsupported k falls back to Portable.
TextonKernel resolveTextonKernel(TextonKernel k);

}  // namespace pcl_terrain::texton
