// Chooses a voting kernel by CPU feature at run time. The SIMD kernels live in their own
// translation units compiled with -mavx2 / -mavx512f -mavx512bw, so the rest of the library stays
// portable (Debian's PCL must not be mixed with -march=native code).
#include "pcl_terrain/hough/vote_kernel.h"

namespace pcl_terrain {
bool voteKernelSupported(VoteKernel k) {
  switch (k) {
    case VoteKernel::Avx2:
      return __builtin_cpu_supports("avx2");
    case VoteKernel::Avx512:
      return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw");
    default:
      return true;
  }
}

VoteKernel bestVoteKernel() {
  if (voteKernelSupported(VoteKernel::Avx512)) return VoteKernel::Avx512;
  if (voteKernelSupported(VoteKernel::Avx2)) return VoteKernel::Avx2;
  return VoteKernel::Portable;
}

namespace detail {
void vote(VoteKernel k, const VoteGeometry& g, const VotePoints& pts, std::uint32_t* counts) {
  if (k == VoteKernel::Auto) k = bestVoteKernel();
  if (!voteKernelSupported(k)) k = VoteKernel::Portable;
  switch (k) {
    case VoteKernel::Reference:
      voteReference(g, pts, counts);
      return;
    case VoteKernel::Avx2:
      voteAvx2(g, pts, counts);
      return;
    case VoteKernel::Avx512:
      voteAvx512(g, pts, counts);
      return;
    default:
      votePortable(g, pts, counts);
      return;
  }
}
}  // namespace detail

}  // namespace pcl_terrain
