// ConvolutionPlan's register-blocked loops compiled with -mavx2 (see CMakeLists.txt), 8 floats
// per ymm register. Only called after a run-time check (resolveTextonKernel).
#include "convolution_kernel.h"

namespace pcl_terrain::texton::detail {

void convolveAvx2(const PlanTaps& plan, const float* padded, int pw, int width, int height,
                  float* tmp, float* out) {
  ConvolutionKernel<8>::run(plan, padded, pw, width, height, tmp, out);
}

}  // namespace pcl_terrain::texton::detail
