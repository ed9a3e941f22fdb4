// Bit-sliced one-hot voting with AVX2: 8 angle pairs per register, each point broadcast. The float
// arithmetic is exactly the contract's (no FMA); floor is roundps toward -inf, then a truncating
// convert (exact on integers; NaN and out-of-range give INT_MIN, which votes nothing). Without
// ternary logic a full adder costs five instructions. See vote_bitslice.h for the counting scheme.
#include "vote_bitslice.h"

#include <immintrin.h>

namespace pcl_terrain::detail {
namespace {

struct Avx2Ops {
  using V = __m256i;
  static constexpr int kLanes = 8;
  // 128 points per tree: with 16 ymm registers the upper counter planes live on the stack, so the
  // ripple into them must be rare (measured: 16 points 4.5, 64 points 5.1, 128 points 5.25 G
  // votes/s).
  static constexpr int kTreeLevels = 7;

  /// \brief Per-group constants kept in registers across all points.
  struct Lanes {
    __m256 nx, ny, nz, d_min, inv_res;
    __m256i one, offset;
  };

  static Lanes lanes(const VoteGeometry& g, std::size_t first, int offset) {
    return {_mm256_loadu_ps(g.normal_x + first),
            _mm256_loadu_ps(g.normal_y + first),
            _mm256_loadu_ps(g.normal_z + first),
            _mm256_set1_ps(g.d_min),
            _mm256_set1_ps(g.inv_d_resolution),
            _mm256_set1_epi32(1),
            _mm256_set1_epi32(offset)};
  }

  /// \brief One-hot word of the point's bin per lane (bins outside [0, 32) shift out).
  template <bool kShifted>
  static PCL_TERRAIN_VOTE_INLINE V word(const Lanes& l, float x, float y, float z) {
    const __m256 d = _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(l.nx, _mm256_set1_ps(x)),
                                                 _mm256_mul_ps(l.ny, _mm256_set1_ps(y))),
                                   _mm256_mul_ps(l.nz, _mm256_set1_ps(z)));
    const __m256 u = _mm256_mul_ps(_mm256_sub_ps(d, l.d_min), l.inv_res);
    __m256i bin =
        _mm256_cvttps_epi32(_mm256_round_ps(u, _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC));
    if constexpr (kShifted) bin = _mm256_sub_epi32(bin, l.offset);
    return _mm256_sllv_epi32(l.one, bin);
  }

  /// \brief (sum, carry) = sum + a + b bitwise.
  static PCL_TERRAIN_VOTE_INLINE void fullAdd(V& sum, V a, V b, V& carry) {
    const V u = _mm256_xor_si256(sum, a);
    carry = _mm256_or_si256(_mm256_and_si256(sum, a), _mm256_and_si256(u, b));
    sum = _mm256_xor_si256(u, b);
  }
  static PCL_TERRAIN_VOTE_INLINE V andv(V a, V b) { return _mm256_and_si256(a, b); }
  static PCL_TERRAIN_VOTE_INLINE V xorv(V a, V b) { return _mm256_xor_si256(a, b); }
  static PCL_TERRAIN_VOTE_INLINE V zero() { return _mm256_setzero_si256(); }
  static PCL_TERRAIN_VOTE_INLINE void store(std::uint32_t* p, V v) {
    _mm256_store_si256(reinterpret_cast<__m256i*>(p), v);
  }

  /// \brief Per lane, the count of bin b: bit b of plane j is bit j of the count.
  static V gatherBit(const V* planes, int b) {
    const __m128i shift = _mm_cvtsi32_si128(b);
    const __m256i one = _mm256_set1_epi32(1);
    __m256i acc = _mm256_setzero_si256();
    for (int j = 0; j < bitslice::kCounterPlanes; ++j) {
      const __m256i bit = _mm256_and_si256(_mm256_srl_epi32(planes[j], shift), one);
      acc = _mm256_or_si256(acc, _mm256_sll_epi32(bit, _mm_cvtsi32_si128(j)));
    }
    return acc;
  }
};

}  // namespace

void voteAvx2(const VoteGeometry& g, const VotePoints& pts, std::uint32_t* counts) {
  bitslice::voteBitSliced<Avx2Ops>(g, pts, counts);
}

}  // namespace pcl_terrain::detail
