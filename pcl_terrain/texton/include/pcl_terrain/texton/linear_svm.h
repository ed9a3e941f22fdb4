#pragma once
/// \file linear_svm.h
/// \brief One-vs-rest linear SVMs trained by dual coordinate descent (Hsieh et al., ICML 2008,
/// squared hinge loss), the classifier behind the kernel-mapped texton features.

#include <cstdint>
#include <vector>

namespace pcl_terrain::texton {

/// \brief Training settings.
struct LinearSvmSettings {
  double c = 10.0;  ///< \brief cost of margin violations (> 0): larger fits the training set harder
  int max_epochs = 200;  ///< \brief passes over the training set at most
  /// \brief stop when the largest projected gradient of a pass is below this
  double tolerance = 1e-3;
  std::uint32_t seed = 1;  ///< \brief seed of the visiting order (std::mt19937)

  /// \brief Throws std::invalid_argument naming the first impossible field.
  void validate() const;
};

/// \brief One weight vector per class, bias as the last weight (the input gets an implicit 1).
class LinearSvm {
 public:
  /// \brief Trains classes one-vs-rest on rows x (all of equal length) with labels y in [0,
  /// classes). \return false for no rows, rows of different length, a label out of range or a class
  /// with no row.
  bool train(const std::vector<std::vector<float>>& x, const std::vector<int>& y, int classes,
             const LinearSvmSettings& params = LinearSvmSettings());
  /// \brief Decision value w_c . [x, 1] per class (larger = more likely); empty when untrained or
  /// x has the wrong length.
  std::vector<double> scores(const std::vector<float>& x) const;

  /// \brief Input length (without the bias), 0 when untrained.
  int dims() const { return weights_.empty() ? 0 : static_cast<int>(weights_[0].size()) - 1; }
  /// \brief The weight vectors, one per class, bias last.
  const std::vector<std::vector<float>>& weights() const { return weights_; }
  /// \brief Installs weights read from a model file. \throws std::invalid_argument for ragged rows.
  void setWeights(std::vector<std::vector<float>> weights);

 private:
  std::vector<std::vector<float>> weights_;
};

}  // namespace pcl_terrain::texton
