// ConvolutionPlan's register-blocked loops at the baseline instruction set (4 floats per SSE2
// register).
#include "convolution_kernel.h"

namespace pcl_terrain::texton::detail {

void convolvePortable(const PlanTaps& plan, const float* padded, int pw, int width, int height,
                      float* tmp, float* out) {
  ConvolutionKernel<4>::run(plan, padded, pw, width, height, tmp, out);
}

}  // namespace pcl_terrain::texton::detail
