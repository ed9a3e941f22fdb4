// The batched FFT at the baseline instruction set: 4 lanes (one SSE2 register on x86-64).
#include "batch_fft_kernel.h"

namespace pcl_terrain::texton::detail {

void batchFftPortable(const BatchFftPlan& plan, bool inverse, const BatchFftIo& io,
                      float* scratch) {
  BatchFftKernel<4>::run(plan, inverse, io, scratch);
}

}  // namespace pcl_terrain::texton::detail
