// Bit-sliced one-hot voting with AVX-512 (F + BW + VL): 16 angle pairs per register, each point
// broadcast. The float arithmetic is exactly the contract's (mul, mul, add, mul, add, sub, mul, no
// FMA); floor and conversion are one instruction (convert with round-toward-negative-infinity),
// and a full adder is two ternary-logic instructions. See vote_bitslice.h for the counting scheme.
#include "vote_bitslice.h"

// GCC 12's avx512fintrin.h builds its unmasked intrinsics on a self-initialised "undefined"
// register, which -Wmaybe-uninitialized reports once per inlined call: a false positive.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <immintrin.h>

namespace pcl_terrain::detail {
namespace {

struct Avx512Ops {
  using V = __m512i;
  static constexpr int kLanes = 16;
  static constexpr int kTreeLevels = 6;  // 64 points per block: 63 full adders, then a short ripple

  /// \brief Per-group constants kept in registers across all points.
  struct Lanes {
    __m512 nx, ny, nz, d_min, inv_res;
    __m512i one, offset;
  };

  static Lanes lanes(const VoteGeometry& g, std::size_t first, int offset) {
    return {_mm512_loadu_ps(g.normal_x + first),
            _mm512_loadu_ps(g.normal_y + first),
            _mm512_loadu_ps(g.normal_z + first),
            _mm512_set1_ps(g.d_min),
            _mm512_set1_ps(g.inv_d_resolution),
            _mm512_set1_epi32(1),
            _mm512_set1_epi32(offset)};
  }

  /// \brief One-hot word of the point's bin per lane; NaN / out of int range convert to INT_MIN
  /// and, like every bin outside [0, 32), shift the bit out (sllv gives 0 for counts >= 32).
  template <bool kShifted>
  static PCL_TERRAIN_VOTE_INLINE V word(const Lanes& l, float x, float y, float z) {
    const __m512 d = _mm512_add_ps(_mm512_add_ps(_mm512_mul_ps(l.nx, _mm512_set1_ps(x)),
                                                 _mm512_mul_ps(l.ny, _mm512_set1_ps(y))),
                                   _mm512_mul_ps(l.nz, _mm512_set1_ps(z)));
    const __m512 u = _mm512_mul_ps(_mm512_sub_ps(d, l.d_min), l.inv_res);
    __m512i bin = _mm512_cvt_roundps_epi32(u, _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC);
    if constexpr (kShifted) bin = _mm512_sub_epi32(bin, l.offset);
    return _mm512_sllv_epi32(l.one, bin);
  }

  /// \brief (sum, carry) = sum + a + b bitwise: 0x96 is a^b^c, 0xE8 is majority(a, b, c).
  static PCL_TERRAIN_VOTE_INLINE void fullAdd(V& sum, V a, V b, V& carry) {
    carry = _mm512_ternarylogic_epi32(sum, a, b, 0xE8);
    sum = _mm512_ternarylogic_epi32(sum, a, b, 0x96);
  }
  static PCL_TERRAIN_VOTE_INLINE V andv(V a, V b) { return _mm512_and_si512(a, b); }
  static PCL_TERRAIN_VOTE_INLINE V xorv(V a, V b) { return _mm512_xor_si512(a, b); }
  static PCL_TERRAIN_VOTE_INLINE V zero() { return _mm512_setzero_si512(); }
  static PCL_TERRAIN_VOTE_INLINE void store(std::uint32_t* p, V v) {
    _mm512_store_si512(reinterpret_cast<void*>(p), v);
  }

  /// \brief Per lane, the count of bin b: bit b of plane j is bit j of the count.
  static V gatherBit(const V* planes, int b) {
    const __m128i shift = _mm_cvtsi32_si128(b);
    const __m512i one = _mm512_set1_epi32(1);
    __m512i acc = _mm512_setzero_si512();
    for (int j = 0; j < bitslice::kCounterPlanes; ++j) {
      const __m512i bit = _mm512_and_si512(_mm512_srl_epi32(planes[j], shift), one);
      acc = _mm512_or_si512(acc, _mm512_sll_epi32(bit, _mm_cvtsi32_si128(j)));
    }
    return acc;
  }
};

}  // namespace

void voteAvx512(const VoteGeometry& g, const VotePoints& pts, std::uint32_t* counts) {
  bitslice::voteBitSliced<Avx512Ops>(g, pts, counts);
}

}  // namespace pcl_terrain::detail
