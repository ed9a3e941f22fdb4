// The levelling loop of HoughPlaneClassifier on raw point records (see level_kernel.h).
#include "pcl_terrain/hough/level_kernel.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace pcl_terrain::detail {

std::size_t levelRecords(const float* points, std::size_t stride, std::size_t n, const float* a,
                         const float* b, float* x, float* y, float* z) {
  std::size_t finite = 0, i = 0;
#if defined(__SSE2__)
  // Four records transposed into x, y, z lanes; a finite point's (x - x) + (y - y) + (z - z) is
  // 0, a NaN or infinite coordinate makes it NaN: exactly std::isfinite of all three.
  const __m128 a0 = _mm_set1_ps(a[0]), a1 = _mm_set1_ps(a[1]), a2 = _mm_set1_ps(a[2]);
  const __m128 a3 = _mm_set1_ps(a[3]), a4 = _mm_set1_ps(a[4]), a5 = _mm_set1_ps(a[5]);
  const __m128 a6 = _mm_set1_ps(a[6]), a7 = _mm_set1_ps(a[7]), a8 = _mm_set1_ps(a[8]);
  const __m128 b0 = _mm_set1_ps(b[0]), b1 = _mm_set1_ps(b[1]), b2 = _mm_set1_ps(b[2]);
  const __m128 zero = _mm_setzero_ps();
  __m128i count = _mm_setzero_si128();  // per lane, subtracted: all-ones masks are -1
  // Lane counts stay far below 2^31: at most n / 4 each, and n < 2^31 (PCL's index type).
  for (; i + 4 <= n; i += 4) {
    __m128 px = _mm_loadu_ps(points + i * stride);
    __m128 py = _mm_loadu_ps(points + (i + 1) * stride);
    __m128 pz = _mm_loadu_ps(points + (i + 2) * stride);
    __m128 pw = _mm_loadu_ps(points + (i + 3) * stride);
    _MM_TRANSPOSE4_PS(px, py, pz, pw);
    _mm_storeu_ps(x + i, _mm_add_ps(_mm_add_ps(_mm_add_ps(_mm_mul_ps(a0, px), _mm_mul_ps(a1, py)),
                                               _mm_mul_ps(a2, pz)),
                                    b0));
    _mm_storeu_ps(y + i, _mm_add_ps(_mm_add_ps(_mm_add_ps(_mm_mul_ps(a3, px), _mm_mul_ps(a4, py)),
                                               _mm_mul_ps(a5, pz)),
                                    b1));
    _mm_storeu_ps(z + i, _mm_add_ps(_mm_add_ps(_mm_add_ps(_mm_mul_ps(a6, px), _mm_mul_ps(a7, py)),
                                               _mm_mul_ps(a8, pz)),
                                    b2));
    const __m128 f =
        _mm_add_ps(_mm_add_ps(_mm_sub_ps(px, px), _mm_sub_ps(py, py)), _mm_sub_ps(pz, pz));
    count = _mm_sub_epi32(count, _mm_castps_si128(_mm_cmpeq_ps(f, zero)));
  }
  alignas(16) int lanes[4];
  _mm_store_si128(reinterpret_cast<__m128i*>(lanes), count);
  finite = static_cast<std::size_t>(lanes[0]) + static_cast<std::size_t>(lanes[1]) +
           static_cast<std::size_t>(lanes[2]) + static_cast<std::size_t>(lanes[3]);
#endif
  for (; i < n; ++i) {
    const float* p = points + i * stride;
    x[i] = a[0] * p[0] + a[1] * p[1] + a[2] * p[2] + b[0];
    y[i] = a[3] * p[0] + a[4] * p[1] + a[5] * p[2] + b[1];
    z[i] = a[6] * p[0] + a[7] * p[1] + a[8] * p[2] + b[2];
    finite += ((p[0] - p[0]) + (p[1] - p[1]) + (p[2] - p[2]) == 0.0f) ? 1 : 0;
  }
  return finite;
}

}  // namespace pcl_terrain::detail
