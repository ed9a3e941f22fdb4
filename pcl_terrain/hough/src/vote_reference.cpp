// The seed's Algorithm 2 as written: for every point, for every angle pair, compute the normal
// with trigonometry, then d = n.p, then increment. It is slow on purpose: it is the oracle every
// fast kernel is compared with. It shares planeNormal() with the normal table, so the only thing
// that differs from the fast kernels is where the work is done, never what is computed.
#include "pcl_terrain/hough/plane_hough_space.h"
#include "pcl_terrain/hough/vote_kernel.h"

#include <cmath>

namespace pcl_terrain::detail {

void voteReference(const VoteGeometry& g, const VotePoints& pts, std::uint32_t* counts) {
  for (std::size_t i = 0; i < pts.size; ++i) {
    const float px = pts.x[i], py = pts.y[i], pz = pts.z[i];
    for (std::size_t k = 0; k < g.num_pairs; ++k) {
      const Eigen::Vector3f n = planeNormal(g.rho_x[k], g.rho_y[k]);
      const float d = (n.x() * px + n.y() * py) + n.z() * pz;
      const float b = std::floor((d - g.d_min) * g.inv_d_resolution);
      if (b >= 0.f && b < static_cast<float>(g.num_distance_bins)) {
        ++counts[k * g.num_distance_bins + static_cast<std::size_t>(b)];
      }
    }
  }
}

}  // namespace pcl_terrain::detail
