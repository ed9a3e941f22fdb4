#pragma once
/// \file joint_boost.h
/// \brief JointBoost (Torralba, Murphy and Freeman, PAMI 2007): boosted decision stumps whose
/// split is shared by a subset of the classes, fitted by weighted least squares, as TextonBoost
/// uses it. Works on quantised feature values, so that a round is a histogram per candidate.

#include <cstdint>
#include <vector>

namespace pcl_terrain::texton {

/// \brief One round's weak learner: h(c) = (q > threshold ? a : b) for the classes in `shared`,
/// k[c] for the others (q = the quantised value of feature `feature`).
struct WeakLearner {
  int feature = 0;    ///< \brief index of the feature (into the caller's feature list)
  int threshold = 0;  ///< \brief quantised level; the stump tests q > threshold
  float a = 0.0f;     ///< \brief vote of a shared class above the threshold
  float b = 0.0f;     ///< \brief vote of a shared class at or below the threshold
  std::vector<std::uint8_t> shared;  ///< \brief 1 for each class that shares the stump
  std::vector<float>
      k;  ///< \brief constant vote of every class that does not share it (0 for the shared ones)

  /// \brief h(c) for a quantised value q.
  float vote(int c, int q) const { return shared[c] ? (q > threshold ? a : b) : k[c]; }
};

/// \brief Training settings.
struct JointBoostSettings {
  int rounds = 300;        ///< \brief weak learners to fit
  int candidates = 60;     ///< \brief features drawn (with replacement) and tried per round
  std::uint32_t seed = 1;  ///< \brief seed of the candidate draws (std::mt19937)
};

/// \brief Fits the weak learners. values: features x samples quantised values in [0, levels),
/// feature-major (values[f * samples + i]); labels: class of each sample in [0, classes).
/// Every round tries `candidates` random features, every threshold and the greedy forward
/// selection of sharing subsets (TMF's heuristic, O(classes^2) per threshold), and keeps the
/// learner with the least weighted squared error sum_c sum_i w_i^c (z_i^c - h(c))^2, z = +-1.
/// \return empty for inconsistent sizes or fewer than two classes.
std::vector<WeakLearner> trainJointBoost(const std::vector<std::uint8_t>& values, int features,
                                         int levels, const std::vector<int>& labels, int classes,
                                         const JointBoostSettings& params);

}  // namespace pcl_terrain::texton
