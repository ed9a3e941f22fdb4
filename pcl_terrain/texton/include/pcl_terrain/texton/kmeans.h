#pragma once
/// \file kmeans.h
/// \brief Deterministic k-means (k-means++ start, fixed seed, iteration cap) for texton learning.

#include <cstdint>
#include <vector>

namespace pcl_terrain::texton {

/// \brief k-means settings.
struct KMeansSettings {
  /// \brief clusters wanted (fewer are returned when there are fewer distinct points)
  int k = 100;
  /// \brief Lloyd iterations at most; stops earlier when no assignment changes
  int max_iterations = 30;
  std::uint32_t seed = 1;  ///< \brief seed of the k-means++ draws (std::mt19937)
};

/// \brief Clusters rows of data (n x dims, row-major) and returns the centres (k' x dims,
/// row-major).
///
/// Why our own and not pcl::Kmeans: PCL's has no k-means++, no seed and no iteration cap. Why not
/// FLANN's hierarchicalClustering: it returns (b - 1) K + 1 centres, not any k (per-class
/// dictionaries of 10 need exact counts). Single-threaded, so equal inputs give equal centres
/// on every run. Empty clusters are re-seeded with the point farthest from its centre.
std::vector<float> kmeans(const std::vector<float>& data, int dims, const KMeansSettings& params);

/// \brief Index of the centre nearest to point (squared Euclidean), brute force; the k-means
/// oracle.
int nearestCentre(const float* point, const std::vector<float>& centres, int dims,
                  float* squared_distance = nullptr);

}  // namespace pcl_terrain::texton
