// The refinement's band test and moment sums with AVX2 (see hough_decision.cpp, which chooses
// them at run time). Compiled with -mavx2 alone: no fused multiply-add, and the arithmetic is the
// SSE2 and scalar loops' lane by lane, so all three give bit-identical results.
#include "refine_kernels.h"

#include <immintrin.h>

#include <array>

namespace pcl_terrain::detail {

std::size_t bandTestAvx2(const float* x, const float* y, const float* z, std::size_t n, double nx,
                         double ny, double nz, double d, double width, std::uint32_t* out) {
  const auto& positions = kBandMaskPositions;
  const __m256d vnx = _mm256_set1_pd(nx), vny = _mm256_set1_pd(ny), vnz = _mm256_set1_pd(nz);
  const __m256d vd = _mm256_set1_pd(d), vw = _mm256_set1_pd(width);
  const __m256d abs_mask = _mm256_castsi256_pd(_mm256_set1_epi64x(0x7fffffffffffffffLL));
  std::size_t count = 0, k = 0;
  for (; k + 4 <= n; k += 4) {
    const __m256d px = _mm256_cvtps_pd(_mm_loadu_ps(x + k));
    const __m256d py = _mm256_cvtps_pd(_mm_loadu_ps(y + k));
    const __m256d pz = _mm256_cvtps_pd(_mm_loadu_ps(z + k));
    const __m256d e =
        _mm256_sub_pd(_mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(vnx, px), _mm256_mul_pd(vny, py)),
                                    _mm256_mul_pd(vnz, pz)),
                      vd);
    // Ordered, non-signalling <=: NaN is outside, as in the scalar test.
    const unsigned m = static_cast<unsigned>(
        _mm256_movemask_pd(_mm256_cmp_pd(_mm256_and_pd(e, abs_mask), vw, _CMP_LE_OQ)));
    const __m128i at =
        _mm_add_epi32(_mm_set1_epi32(static_cast<int>(k)),
                      _mm_loadu_si128(reinterpret_cast<const __m128i*>(positions[m].data())));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out + count), at);
    count += static_cast<std::size_t>(_mm_popcnt_u32(m));
  }
  for (; k < n; ++k) {
    const double px = x[k], py = y[k], pz = z[k];
    out[count] = static_cast<std::uint32_t>(k);
    count += std::abs(nx * px + ny * py + nz * pz - d) <= width ? 1 : 0;
  }
  return count;
}

void sumMomentsAvx2(const float* xs, const float* ys, const float* zs, const std::uint32_t* at,
                    std::size_t count, double* sums) {
  // Lanes: [n, x, y, z], [xx, xy, xz, yy], [yz, zz]; each sum gets Moments::add's terms in order.
  __m256d n_x_y_z = _mm256_setzero_pd(), xx_xy_xz_yy = _mm256_setzero_pd();
  __m128d yz_zz = _mm_setzero_pd();
  for (std::size_t j = 0; j < count; ++j) {
    const std::uint32_t k = at[j];
    const __m256d p = _mm256_cvtps_pd(_mm_set_ps(zs[k], ys[k], xs[k], 1.0f));  // [1, x, y, z]
    n_x_y_z = _mm256_add_pd(n_x_y_z, p);
    const __m256d xxxy = _mm256_permute4x64_pd(p, _MM_SHUFFLE(2, 1, 1, 1));  // [x, x, x, y]
    const __m256d xyzy = _mm256_permute4x64_pd(p, _MM_SHUFFLE(2, 3, 2, 1));  // [x, y, z, y]
    xx_xy_xz_yy = _mm256_add_pd(xx_xy_xz_yy, _mm256_mul_pd(xxxy, xyzy));
    const __m128d yz = _mm256_extractf128_pd(p, 1);  // [y, z]
    const __m128d zz = _mm_unpackhi_pd(yz, yz);      // [z, z]
    yz_zz = _mm_add_pd(yz_zz, _mm_mul_pd(yz, zz));
  }
  _mm256_storeu_pd(sums, n_x_y_z);
  _mm256_storeu_pd(sums + 4, xx_xy_xz_yy);
  _mm_storeu_pd(sums + 8, yz_zz);
}

}  // namespace pcl_terrain::detail
