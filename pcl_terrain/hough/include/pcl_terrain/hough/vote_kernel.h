#pragma once
/// \file vote_kernel.h
/// \brief The interchangeable implementations of plane-Hough voting and what they share.
///
/// Every kernel computes, for each finite point p and each angle pair k,
///   d   = (nx[k] * p.x + ny[k] * p.y) + nz[k] * p.z        (float, in this order, no fused
///   multiply-add) bin = floor((d - d_min) * inv_d_resolution)            (float), kept if 0 <= bin
///   < num_distance_bins
/// and adds one to counts[k * num_distance_bins + bin]. The arithmetic is spelled out so that all
/// kernels, scalar or SIMD, produce bit-identical accumulators (the project builds with
/// -ffp-contract=off).

#include <pcl_terrain/common/enum_names.h>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace pcl_terrain {

/// \brief Which voting implementation to use.
enum class VoteKernel {
  Auto,       ///< the fastest one this CPU supports
  Reference,  ///< the seed's loops as written, trigonometry inside the loop: the test oracle
  Portable,   ///< precomputed normal table, plain C++ (runs everywhere)
  Avx2,       ///< bit-sliced one-hot counting with AVX2
  Avx512      ///< bit-sliced one-hot counting with AVX-512 (F + BW)
};

/// \brief The values --kernel accepts, in the order its help lists them.
constexpr auto enumNameTable(VoteKernel) {
  return makeEnumNames<VoteKernel>("vote kernel", "auto",
                                   {"auto", "reference", "portable", "avx2", "avx512"});
}
/// \brief True if this CPU can run kernel k (Auto, Reference and Portable always can).
bool voteKernelSupported(VoteKernel k);
/// \brief The kernel Auto resolves to on this CPU.
VoteKernel bestVoteKernel();

/// \brief Number of angle pairs the normal table is padded to a multiple of (one AVX-512 register).
constexpr std::size_t kVoteLanes = 16;

/// \brief Geometry of a Hough space as the kernels read it. Arrays are owned by PlaneHoughSpace.
struct VoteGeometry {
  const float* normal_x = nullptr;  ///< \brief unit normals, padded with NaN up to padded_pairs
  const float* normal_y = nullptr;  ///< \brief see normal_x
  const float* normal_z = nullptr;  ///< \brief see normal_x
  const float* rho_x = nullptr;  ///< \brief rho_x of each angle pair [rad] (reference kernel only)
  const float* rho_y = nullptr;  ///< \brief rho_y of each angle pair [rad] (reference kernel only)
  std::size_t num_pairs = 0;     ///< \brief real angle pairs
  std::size_t padded_pairs = 0;  ///< \brief num_pairs rounded up to kVoteLanes
  float d_min = 0.f;             ///< \brief lower edge of distance bin 0 [m]
  float inv_d_resolution = 0.f;  ///< \brief 1 / bin width [1/m]
  int num_distance_bins = 0;     ///< \brief number of distance bins
};

/// \brief Points as coordinate arrays [m].
struct VotePoints {
  const float* x = nullptr;  ///< \brief x coordinates
  const float* y = nullptr;  ///< \brief y coordinates
  const float* z = nullptr;  ///< \brief z coordinates
  std::size_t size = 0;      ///< \brief number of points
};

namespace detail {
/// \brief Each adds the votes of pts to counts (size num_pairs * num_distance_bins).
void voteReference(const VoteGeometry& g, const VotePoints& pts, std::uint32_t* counts);
void votePortable(const VoteGeometry& g, const VotePoints& pts, std::uint32_t* counts);
void voteAvx2(const VoteGeometry& g, const VotePoints& pts, std::uint32_t* counts);
void voteAvx512(const VoteGeometry& g, const VotePoints& pts, std::uint32_t* counts);
/// \brief Runs kernel k (Auto resolved); falls back to Portable if k is unsupported on this CPU.
void vote(VoteKernel k, const VoteGeometry& g, const VotePoints& pts, std::uint32_t* counts);
}  // namespace detail

}  // namespace pcl_terrain
