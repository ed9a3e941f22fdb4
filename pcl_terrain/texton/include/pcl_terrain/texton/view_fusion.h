#pragma once
/// \file view_fusion.h
/// \brief Multi-view fusion of one sample's view histograms (seed, section 5.6.3, Tables 6.1/6.2).

#include <pcl_terrain/common/enum_names.h>

#include <string>
#include <vector>

namespace pcl_terrain::texton {

/// \brief How the views' histograms become one.
enum class Fusion {
  Average,  ///< bin-wise mean (the seed's best)
  Minimum,  ///< bin-wise minimum, then L1-renormalised
  /// |h_i - h_(i+1)| averaged over consecutive pairs, then L1-renormalised (the seed's worst)
  Subtraction
};

/// \brief The multi-view fusion names of --fusion and model files.
constexpr auto enumNameTable(Fusion) {
  return makeEnumNames<Fusion>("fusion", "?", {"average", "minimum", "subtraction"});
}

/// \brief Fuses equal-length histograms. One view is returned unchanged, whatever the method.
/// The results are renormalised to sum 1 (when the sum is > 0) so that histogram intersection
/// stays 1 - 0.5 L1 and chi-squared stays defined; the seed does not say whether it renormalised.
std::vector<float> fuseViews(const std::vector<std::vector<float>>& views, Fusion fusion);

}  // namespace pcl_terrain::texton
