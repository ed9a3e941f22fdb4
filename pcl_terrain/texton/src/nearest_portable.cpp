// Exact nearest texton at the baseline instruction set: 4 pixels per SSE2 register.
#include "nearest_kernel.h"
#include "simd_kernels.h"

namespace pcl_terrain::texton::detail {

void nearestPortable(const float* responses, long n, int dims, const float* centres, int k,
                     int* indices, float* squared_distances, float* scratch) {
  NearestKernel<4>::run(responses, n, dims, centres, k, indices, squared_distances, scratch);
}

}  // namespace pcl_terrain::texton::detail
