// The batched FFT compiled with -mavx2 (see CMakeLists.txt): 8 lanes, one ymm register. Only
// called after a run-time check (resolveTextonKernel).
#include "batch_fft_kernel.h"

namespace pcl_terrain::texton::detail {

void batchFftAvx2(const BatchFftPlan& plan, bool inverse, const BatchFftIo& io, float* scratch) {
  BatchFftKernel<8>::run(plan, inverse, io, scratch);
}

}  // namespace pcl_terrain::texton::detail
