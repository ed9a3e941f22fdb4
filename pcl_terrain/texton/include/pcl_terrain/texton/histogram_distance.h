#pragma once
/// \file histogram_distance.h
/// \brief Distances between L1-normalised histograms; smaller is always more similar.

#include <pcl_terrain/common/enum_names.h>

#include <string>
#include <vector>

namespace pcl_terrain::texton {

/// \brief Histogram distance for the nearest-neighbour classifier.
enum class DistanceType {
  Euclidean,     ///< sqrt(sum (a - b)^2)
  Intersection,  ///< 1 - sum min(a, b); equals 0.5 |a - b|_1 for L1-normalised histograms
  ChiSquared     ///< 0.5 sum (a - b)^2 / (a + b), bins with a + b <= 0 skipped
};

/// \brief The histogram distance names of --distance and model files.
constexpr auto enumNameTable(DistanceType) {
  return makeEnumNames<DistanceType>("distance", "?", {"euclidean", "intersection", "chi2"});
}

/// \brief Distance of the given type between two histograms of equal length.
/// \note Histogram intersection is a similarity; it is turned into 1 - HI here so that every
/// type sorts ascending. FLANN's HistIntersectionDistance does not do this and its nearest
/// neighbour is the *least* similar histogram (flann-lib/flann#212).
double histogramDistance(const std::vector<float>& a, const std::vector<float>& b,
                         DistanceType type);

}  // namespace pcl_terrain::texton
