#pragma once
/// \file texton_histogram.h
/// \brief Texton histograms of an image: hard counts or the seed's soft bins (eq. 5.2).

#include <pcl_terrain/common/enum_names.h>
#include <pcl_terrain/texton/texton_dictionary.h>

#include <string>
#include <vector>

namespace pcl_terrain::texton {

/// \brief How a pixel votes.
enum class BinMode {
  Hard,  ///< one vote for the nearest texton
  Soft   ///< eq. 5.2 weights over the nearest neighbours, normalised to sum 1 per pixel
};

/// \brief The binning names of --bins and model files.
constexpr auto enumNameTable(BinMode) {
  return makeEnumNames<BinMode>("bin mode", "soft", {"hard", "soft"});
}

/// \brief Eq. 5.2 soft-bin weights for k ascending squared distances d: w_i = 1 - d_i / sum d,
/// divided by (k - 1) so they sum to 1 (the raw weights sum to k - 1 = 7 for the seed's 8).
/// When sum d == 0 (pixel on k coincident textons) each gets 1 / k. k == 1 gives w = 1.
void softBinWeights(const float* d, int k, float* w);

/// \brief Histogram with one bin per texton, L1-normalised (sums to 1 over the image's pixels).
/// soft_neighbours: the k of the soft bins (the seed's 8). Empty when responses and dictionary
/// disagree.
std::vector<float> textonHistogram(const TextonDictionary& dictionary,
                                   const ResponseImage& responses, BinMode mode,
                                   int soft_neighbours = 8);

/// \brief The nearest texton of every pixel (the dense texton map), pixels() long.
std::vector<int> textonMap(const TextonDictionary& dictionary, const ResponseImage& responses);

}  // namespace pcl_terrain::texton
