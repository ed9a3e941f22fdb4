#pragma once
/// \file simd_kernels.h
/// \brief The per-instruction-set kernels behind TextonDictionary::nearest and
/// ConvolutionPlan::applyTo (private to the module; dispatched by TextonKernel).

namespace pcl_terrain::texton::detail {

/// \brief A ConvolutionPlan's taps as the kernels read them (arrays owned by the plan).
struct PlanTaps {
  int width = 0, height = 0;           ///< \brief cropped kernel size [px]
  bool separable = false;              ///< \brief rank-1 terms (rows, cols) or the dense kernel
  const float* dense = nullptr;        ///< \brief height x width, row-major (dense only)
  int terms = 0;                       ///< \brief rank-1 terms (separable only)
  const float* const* rows = nullptr;  ///< \brief per term, width taps along x
  const float* const* cols = nullptr;  ///< \brief per term, height taps along y
};

/// \brief Filters the mirrored-padded image (pw floats per row) into out (width x height);
/// tmp: (height + plan.height - 1) x width floats. Same results as ConvolutionPlan::apply.
void convolvePortable(const PlanTaps& plan, const float* padded, int pw, int width, int height,
                      float* tmp, float* out);
/// \brief The same with AVX2 (bit-identical).
void convolveAvx2(const PlanTaps& plan, const float* padded, int pw, int width, int height,
                  float* tmp, float* out);

/// \brief Nearest of k textons (k x dims) for n pixels (n x dims); scratch: dims * 8 + k floats.
void nearestPortable(const float* responses, long n, int dims, const float* centres, int k,
                     int* indices, float* squared_distances, float* scratch);
/// \brief The same, 8 pixels per AVX2 register, screening with FMA (same results, see
/// nearest_kernel.h).
void nearestAvx2(const float* responses, long n, int dims, const float* centres, int k,
                 int* indices, float* squared_distances, float* scratch);

}  // namespace pcl_terrain::texton::detail
