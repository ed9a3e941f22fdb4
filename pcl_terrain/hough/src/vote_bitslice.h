#pragma once
/// \file vote_bitslice.h
/// \brief Private: the bit-sliced one-hot vote counter shared by the AVX2 and AVX-512 kernels.
///
/// Why: incrementing a counter in memory per vote stalls on store forwarding (~2e9 votes/s at
/// best). Instead each SIMD lane holds one angle pair; a point becomes, per lane, the one-hot word
/// 1 << bin (bins outside [0, 32) and NaN shift out and vote nothing). Words are summed bit-plane
/// by bit-plane with a Harley-Seal tree of full adders, so counts live in registers as binary
/// numbers spread over kCounterPlanes words; they are written to memory once per tile of points.
/// More than 32 distance bins take several passes, each with the bin index offset by 32.
///
/// Only included by the SIMD translation units. Everything is a template over an Ops type that each
/// unit defines in an anonymous namespace, so every instantiation has internal linkage and no code
/// compiled for AVX-512 can be picked by the linker for a portable caller. For the same reason the
/// header uses no standard-library templates.

#include "pcl_terrain/hough/vote_kernel.h"

#include <cstddef>
#include <cstdint>

#define PCL_TERRAIN_VOTE_INLINE inline __attribute__((always_inline))
#define PCL_TERRAIN_VOTE_INLINE_LAMBDA __attribute__((always_inline))

namespace pcl_terrain::detail::bitslice {

/// \brief Bit planes per counter: a tile never holds more than 2^15 - 1 votes per cell.
constexpr int kCounterPlanes = 15;
/// \brief Points per tile: a multiple of every block size (up to 128) and below 2^kCounterPlanes.
constexpr std::size_t kTilePoints = (std::size_t{1} << kCounterPlanes) - 128;
/// \brief Distance bins one pass can count: the bits of a 32-bit lane.
constexpr int kBinsPerPass = 32;

/// \brief Adds the 2^L one-hot words of points base .. base + 2^L - 1 into the running bit planes
/// planes[0 .. L-1] (weights 1 .. 2^(L-1)) and returns the carry word, of weight 2^L.
/// Each level is one full adder: (planes[L-1], carry) = planes[L-1] + x + y.
template <class Ops, int L, int Base, class Words>
PCL_TERRAIN_VOTE_INLINE typename Ops::V addTree(typename Ops::V* planes, const Words& words) {
  using V = typename Ops::V;
  V x, y;
  if constexpr (L == 1) {
    x = words(Base);
    y = words(Base + 1);
  } else {
    x = addTree<Ops, L - 1, Base>(planes, words);
    y = addTree<Ops, L - 1, Base + (1 << (L - 1))>(planes, words);
  }
  V carry;
  Ops::fullAdd(planes[L - 1], x, y, carry);
  return carry;
}

/// \brief Counts one block of 2^Ops::kTreeLevels points read from x, y, z.
template <class Ops, bool kShifted>
PCL_TERRAIN_VOTE_INLINE void addBlock(typename Ops::V* planes, const typename Ops::Lanes& lanes,
                                      const float* x, const float* y, const float* z) {
  using V = typename Ops::V;
  constexpr int L = Ops::kTreeLevels;
  const auto words = [&](int j) PCL_TERRAIN_VOTE_INLINE_LAMBDA {
    return Ops::template word<kShifted>(lanes, x[j], y[j], z[j]);
  };
  V carry = addTree<Ops, L, 0>(planes, words);
  // Ripple the weight-2^L carry into the upper planes (half adders); rare, so cheap.
#pragma GCC unroll 16
  for (int j = L; j < kCounterPlanes; ++j) {
    const V next = Ops::andv(planes[j], carry);
    planes[j] = Ops::xorv(planes[j], carry);
    carry = next;
  }
}

/// \brief Adds the counts held in planes (lanes = pairs first.., bits = bins offset..) to counts.
template <class Ops>
inline void flushPlanes(const typename Ops::V* planes, const VoteGeometry& g, std::size_t first,
                        int offset, std::uint32_t* counts) {
  constexpr int W = Ops::kLanes;
  const int remaining = g.num_distance_bins - offset;
  const int nb = remaining < kBinsPerPass ? remaining : kBinsPerPass;
  alignas(64) std::uint32_t per_bin[kBinsPerPass][W];
  for (int b = 0; b < nb; ++b) Ops::store(per_bin[b], Ops::gatherBit(planes, b));
  const std::size_t left = g.num_pairs - first;
  const int lanes = left < static_cast<std::size_t>(W) ? static_cast<int>(left) : W;
  for (int lane = 0; lane < lanes; ++lane) {
    std::uint32_t* row = counts + (first + lane) * g.num_distance_bins + offset;
    for (int b = 0; b < nb; ++b) row[b] += per_bin[b][lane];
  }
}

/// \brief One pass over all angle pairs and points for the bins offset .. offset + 31.
template <class Ops, bool kShifted>
void votePass(const VoteGeometry& g, const VotePoints& pts, std::uint32_t* counts, int offset) {
  using V = typename Ops::V;
  constexpr std::size_t kBlock = std::size_t{1} << Ops::kTreeLevels;
  static_assert(kTilePoints % kBlock == 0, "tiles must hold whole blocks");
  const std::size_t n = pts.size;
  const std::size_t full = n / kBlock * kBlock;
  // The tail (< one block) is copied once and padded with NaN points, which vote nothing.
  alignas(64) float tail_x[kBlock], tail_y[kBlock], tail_z[kBlock];
  for (std::size_t i = 0; i < kBlock; ++i) {
    const bool real = full + i < n;
    tail_x[i] = real ? pts.x[full + i] : __builtin_nanf("");
    tail_y[i] = real ? pts.y[full + i] : __builtin_nanf("");
    tail_z[i] = real ? pts.z[full + i] : __builtin_nanf("");
  }
  for (std::size_t first = 0; first < g.num_pairs; first += Ops::kLanes) {
    const typename Ops::Lanes lanes = Ops::lanes(g, first, offset);
    for (std::size_t t0 = 0; t0 < n; t0 += kTilePoints) {
      const std::size_t t1 = n - t0 > kTilePoints ? t0 + kTilePoints : n;
      const std::size_t blocks_end = t1 < full ? t1 : full;
      V planes[kCounterPlanes];
      for (V& p : planes) p = Ops::zero();
      for (std::size_t i = t0; i < blocks_end; i += kBlock) {
        addBlock<Ops, kShifted>(planes, lanes, pts.x + i, pts.y + i, pts.z + i);
      }
      if (t1 > blocks_end) addBlock<Ops, kShifted>(planes, lanes, tail_x, tail_y, tail_z);
      flushPlanes<Ops>(planes, g, first, offset, counts);
    }
  }
}

/// \brief The whole kernel: one pass per 32 distance bins.
template <class Ops>
void voteBitSliced(const VoteGeometry& g, const VotePoints& pts, std::uint32_t* counts) {
  if (pts.size == 0 || g.num_pairs == 0 || g.num_distance_bins <= 0) return;
  votePass<Ops, false>(g, pts, counts, 0);
  for (int offset = kBinsPerPass; offset < g.num_distance_bins; offset += kBinsPerPass) {
    votePass<Ops, true>(g, pts, counts, offset);
  }
}

}  // namespace pcl_terrain::detail::bitslice
