// PLACEHOLDER until the bit-sliced kernel lands: forwards to the portable kernel.
#include "pcl_terrain/hough/vote_kernel.h"
namespace pcl_terrain::detail {
void voteAvx512(const VoteGeometry& g, const VotePoints& pts, std::uint32_t* counts) {
  votePortable(g, pts, counts);
}
}  // namespace pcl_terrain::detail
