#pragma once
/// \file level_kernel.h
/// \brief Internal (namespace detail, not API): the levelling loop of HoughPlaneClassifier for
/// clouds without indices, on the raw point records.

#include <cstddef>

namespace pcl_terrain::detail {

/// \brief Levels n point records into coordinate arrays: x[i] = ((a[0] * p.x + a[1] * p.y) +
/// a[2] * p.z) + b[0] (float, in this order, no fused multiply-add), y and z likewise with rows
/// a[3..5], a[6..8]; non-finite points stay non-finite. Returns how many of the n points have
/// three finite coordinates.
/// \param points the first record's x; y and z follow it, and a fourth float (PCL's padding)
/// \param stride distance between records [floats], at least 4
/// \note Four points a step with SSE2; the same arithmetic lane by lane as the scalar loop.
std::size_t levelRecords(const float* points, std::size_t stride, std::size_t n, const float* a,
                         const float* b, float* x, float* y, float* z);

}  // namespace pcl_terrain::detail
