// Precomputed normal table, plain C++: the fallback for CPUs without AVX2.
#include "pcl_terrain/hough/vote_kernel.h"

#include <cmath>

namespace pcl_terrain::detail {

void votePortable(const VoteGeometry& g, const VotePoints& pts, std::uint32_t* counts) {
  const float nbins = static_cast<float>(g.num_distance_bins);
  for (std::size_t i = 0; i < pts.size; ++i) {
    const float px = pts.x[i], py = pts.y[i], pz = pts.z[i];
    std::uint32_t* row = counts;
    for (std::size_t k = 0; k < g.num_pairs; ++k, row += g.num_distance_bins) {
      const float d = (g.normal_x[k] * px + g.normal_y[k] * py) + g.normal_z[k] * pz;
      const float b = std::floor((d - g.d_min) * g.inv_d_resolution);
      if (b >= 0.f && b < nbins) ++row[static_cast<std::size_t>(b)];
    }
  }
}

}  // namespace pcl_terrain::detail
