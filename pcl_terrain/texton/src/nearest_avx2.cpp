// Exact nearest texton compiled with -mavx2 (see CMakeLists.txt): 8 pixels per ymm register.
// Only called after a run-time check (resolveTextonKernel).
#include "nearest_kernel.h"
#include "simd_kernels.h"

namespace pcl_terrain::texton::detail {

void nearestAvx2(const float* responses, long n, int dims, const float* centres, int k,
                 int* indices, float* squared_distances, float* scratch) {
  NearestKernel<8>::run(responses, n, dims, centres, k, indices, squared_distances, scratch);
}

}  // namespace pcl_terrain::texton::detail
