#pragma once
// Internal to the hough module: the AVX2 band test and moment sums of refinePlane
// (hough_decision.cpp chooses them when the CPU has AVX2; refine_avx2.cpp).
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace pcl_terrain::detail {

/// For each 4-bit mask m of points inside the band, the positions (0-3) of its set bits, first
/// count(m) entries (hough_decision.cpp defines it; both band tests read it).
extern const std::array<std::array<std::uint32_t, 4>, 16> kBandMaskPositions;

/// Writes the positions k < n with |(nx x[k] + ny y[k]) + nz z[k] - d| <= width (in double) to
/// out (room for n + 3) and returns how many.
std::size_t bandTestAvx2(const float* x, const float* y, const float* z, std::size_t n, double nx,
                         double ny, double nz, double d, double width, std::uint32_t* out);

/// The ten sums of Moments (n, x, y, z, xx, xy, xz, yy, yz, zz, in that order) of the points at
/// at[0, count), added in that order.
void sumMomentsAvx2(const float* xs, const float* ys, const float* zs, const std::uint32_t* at,
                    std::size_t count, double* sums);

}  // namespace pcl_terrain::detail
