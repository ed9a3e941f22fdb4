#pragma once
/// \file vlad.h
/// \brief VLAD encoding of filter responses against a texton dictionary (Jegou et al., CVPR 2010):
/// per texton, the sum of the residuals of the pixels assigned to it. Where a histogram keeps
/// only how many pixels fell near each texton, VLAD also keeps on which side of it they fell.

#include <pcl_terrain/texton/texton_dictionary.h>

#include <vector>

namespace pcl_terrain::texton {

/// \brief size() x dims() values: for texton k, sum over pixels p with nearest[p] == k of
/// (response(p) - texton k); then the signed square root of every value and L2 normalisation of
/// the whole vector (all zeros stays zeros). nearest holds one texton index per pixel.
/// Empty when sizes disagree.
std::vector<float> vladEncode(const TextonDictionary& dictionary, const ResponseImage& responses,
                              const std::vector<int>& nearest);

}  // namespace pcl_terrain::texton
