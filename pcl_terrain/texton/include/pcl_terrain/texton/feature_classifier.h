#pragma once
/// \file feature_classifier.h
/// \brief The last stage of the texton classifier: labels a feature vector (texton and colour
/// histograms, optionally VLAD) by nearest neighbour, nearest class mean or kernel-mapped linear
/// SVMs.

#include <pcl_terrain/common/enum_names.h>
#include <pcl_terrain/common/status.h>
#include <pcl_terrain/texton/histogram_distance.h>
#include <pcl_terrain/texton/kernel_map.h>
#include <pcl_terrain/texton/linear_svm.h>

#include <limits>
#include <string>
#include <vector>

namespace pcl_terrain::texton {

/// \brief Which classifier.
enum class ClassifierType {
  NearestNeighbour,  ///< the seed's: class of the nearest training feature
  NearestClassMean,  ///< class whose mean training feature is nearest
  Svm                ///< one-vs-rest linear SVMs on the homogeneous kernel map of the histograms
};

/// \brief The classifier names of --classifier and model files.
constexpr auto enumNameTable(ClassifierType) {
  return makeEnumNames<ClassifierType>("classifier", "?", {"nn", "ncm", "svm"});
}

/// \brief What a classification returns.
struct TextonResult {
  /// \brief ok, or insufficient_data when the input could not be classified (nothing trained, no
  /// feature)
  Status status = Status::InsufficientData;
  std::string label;  ///< \brief the winning class
  /// \brief The winner's dissimilarity: the histogram distance (nn, ncm) or minus the SVM
  /// decision value (svm); smaller is better for every classifier.
  double best_distance = std::numeric_limits<double>::infinity();
  std::string second_label;  ///< \brief the runner-up class ("" with one class)
  /// \brief the runner-up's dissimilarity
  double second_distance = std::numeric_limits<double>::infinity();
};

/// \brief Winner and runner-up of per-class dissimilarities (classes[i] has distances[i]);
/// ties go to the class listed first.
TextonResult resultFromClassDistances(const std::vector<std::string>& classes,
                                      const std::vector<double>& distances);

/// \brief Nearest and second-nearest class of histogram h among labelled training histograms.
/// Distances are per-class minima, so "second" is the nearest *other* class, not a second sample
/// of the same one. Shared by the texton classifier and the LBP baseline.
TextonResult nearestClasses(const std::vector<float>& h,
                            const std::vector<std::vector<float>>& histograms,
                            const std::vector<std::string>& labels, DistanceType distance);

/// \brief Settings of FeatureClassifier.
struct FeatureClassifierSettings {
  ClassifierType type = ClassifierType::Svm;         ///< \brief which classifier
  DistanceType distance = DistanceType::ChiSquared;  ///< \brief histogram distance of nn and ncm
  KernelType kernel = KernelType::Chi2;  ///< \brief kernel the SVM's feature map approximates
  LinearSvmSettings svm;                 ///< \brief SVM training settings
};

/// \brief Trained on labelled feature vectors whose first histogram_dims entries are histograms
/// (>= 0) and whose remaining entries (a VLAD block) are used as they are by the SVM.
class FeatureClassifier {
 public:
  /// \brief Learns from equal-length features. nn and ncm need histogram_dims == feature length.
  /// \return false for no features, ragged or mismatched inputs, or an SVM that cannot train.
  bool train(const std::vector<std::vector<float>>& features,
             const std::vector<std::string>& labels, int histogram_dims,
             const FeatureClassifierSettings& settings);
  /// \brief Per class of classes(): distance to the class's nearest training feature (nn), to its
  /// mean (ncm), or minus the SVM decision value (svm). Empty when untrained or f has the wrong
  /// length.
  std::vector<double> classDistances(const std::vector<float>& f) const;
  /// \brief The class with the smallest classDistances() and the runner-up.
  TextonResult classify(const std::vector<float>& f) const;

  /// \brief The settings.
  const FeatureClassifierSettings& settings() const { return settings_; }
  /// \brief Changes the nn/ncm distance; safe after training (the stored features do not depend on
  /// it).
  void setDistance(DistanceType d) { settings_.distance = d; }
  /// \brief Class names, sorted.
  const std::vector<std::string>& classes() const { return classes_; }
  /// \brief True once trained or loaded.
  bool trained() const { return !classes_.empty(); }
  /// \brief Feature length it was trained on.
  int featureDims() const { return feature_dims_; }
  /// \brief Histogram entries at the start of each feature.
  int histogramDims() const { return histogram_dims_; }
  /// \brief nn: the training features; ncm: one mean per class; svm: empty.
  const std::vector<std::vector<float>>& references() const { return references_; }
  /// \brief Class of each reference.
  const std::vector<std::string>& referenceLabels() const { return reference_labels_; }
  /// \brief svm: the trained SVMs.
  const LinearSvm& svm() const { return svm_; }

  /// \brief Installs a model read from disk. \throws std::invalid_argument when sizes disagree.
  void setModel(const FeatureClassifierSettings& settings, int feature_dims, int histogram_dims,
                std::vector<std::string> classes, std::vector<std::vector<float>> references,
                std::vector<std::string> reference_labels,
                std::vector<std::vector<float>> svm_weights);

  /// \brief The SVM's input: the kernel map of the histogram entries, then the rest unchanged.
  std::vector<float> embed(const std::vector<float>& f) const;

 private:
  FeatureClassifierSettings settings_;
  int feature_dims_ = 0, histogram_dims_ = 0;
  std::vector<std::string> classes_;
  std::vector<std::vector<float>> references_;
  std::vector<std::string> reference_labels_;
  LinearSvm svm_;
};

}  // namespace pcl_terrain::texton
