// Precomputed normal table, plain C++: the fallback for CPUs without AVX2.
//
// Why it looks like this: for every point, the bins of a chunk of angle pairs are computed first in
// a branch-free loop the compiler vectorises with baseline SSE2, then counted with scalar
// increments. No floor() call is needed (baseline x86-64 has no rounding instruction, so
// std::floor is a libm call): floor(u) lies in [0, n) exactly when u >= 0 and u < n, and for u >= 0
// truncation is floor. Chunks of pairs keep their counters in L1 while all points stream past.
#include "pcl_terrain/hough/vote_kernel.h"

#include <cstdint>

namespace pcl_terrain::detail {

namespace {
constexpr std::size_t kPairChunk = 256;  // 256 pairs x 30 bins x 4 B = 30 KB of counters
}

void votePortable(const VoteGeometry& g, const VotePoints& pts, std::uint32_t* counts) {
  const std::size_t nbins = static_cast<std::size_t>(g.num_distance_bins);
  const float nbins_f = static_cast<float>(g.num_distance_bins);
  const float d_min = g.d_min, inv = g.inv_d_resolution;
  alignas(64) std::int32_t bins[kPairChunk];
  for (std::size_t k0 = 0; k0 < g.num_pairs; k0 += kPairChunk) {
    const std::size_t kn = g.num_pairs - k0 < kPairChunk ? g.num_pairs - k0 : kPairChunk;
    const float* nx = g.normal_x + k0;
    const float* ny = g.normal_y + k0;
    const float* nz = g.normal_z + k0;
    std::uint32_t* rows = counts + k0 * nbins;
    for (std::size_t i = 0; i < pts.size; ++i) {
      const float px = pts.x[i], py = pts.y[i], pz = pts.z[i];
      for (std::size_t k = 0; k < kn; ++k) {
        const float d = (nx[k] * px + ny[k] * py) + nz[k] * pz;
        const float u = (d - d_min) * inv;
        // NaN fails both comparisons; out-of-range values become -1 before the conversion.
        const float kept = (u >= 0.f && u < nbins_f) ? u : -1.f;
        bins[k] = static_cast<std::int32_t>(kept);
      }
      std::uint32_t* row = rows;
      for (std::size_t k = 0; k < kn; ++k, row += nbins) {
        if (bins[k] >= 0) ++row[bins[k]];
      }
    }
  }
}

}  // namespace pcl_terrain::detail
