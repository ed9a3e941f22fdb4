#pragma once
/// \file texton_classifier.h
/// \brief Texton terrain classifier: train a dictionary and labelled histograms, then label new
/// samples (one or several views) by their nearest training histogram (seed, chapter 5).

#include <pcl_terrain/texton/filter_bank.h>
#include <pcl_terrain/texton/gray_image.h>
#include <pcl_terrain/texton/texton_dictionary.h>
#include <pcl_terrain/texton/texton_params.h>

#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace pcl_terrain::texton {

/// \brief One labelled sample: one image, or several views of the same patch of ground.
struct TextonSample {
  std::string label;               ///< \brief class name
  std::vector<GrayImage> views;    ///< \brief at least one image
};

/// \brief What classify() returns.
struct TextonResult {
  bool ok = false;                 ///< \brief false when the input could not be classified
  std::string label;               ///< \brief class of the nearest training histogram
  double best_distance = std::numeric_limits<double>::infinity();    ///< \brief distance to it (the params' distance)
  std::string second_label;        ///< \brief nearest other class ("" with one class)
  double second_distance = std::numeric_limits<double>::infinity();  ///< \brief distance to the nearest histogram of another class
};

/// \brief Nearest and second-nearest class of histogram h among labelled training histograms.
/// Distances are per-class minima, so "second" is the nearest *other* class, not a second sample
/// of the same one. Shared by the texton classifier and the LBP baseline.
TextonResult nearestClasses(const std::vector<float>& h, const std::vector<std::vector<float>>& histograms,
                            const std::vector<std::string>& labels, DistanceType distance);

/// \brief Texton dictionary + nearest-neighbour classifier over training histograms.
class TextonClassifier {
 public:
  using Ptr = std::shared_ptr<TextonClassifier>;
  using ConstPtr = std::shared_ptr<const TextonClassifier>;

  /// \brief Classifier with the given settings. \throws std::invalid_argument for impossible ones.
  explicit TextonClassifier(const TextonParams& params = TextonParams());

  /// \brief The settings.
  const TextonParams& params() const { return params_; }
  /// \brief Changes the nearest-neighbour distance; safe after training because the training
  /// histograms do not depend on it (bins and fusion do, so they have no setter).
  void setDistance(DistanceType d) { params_.distance = d; }

  /// \brief Learns the dictionary from all samples' views and stores one fused histogram per sample.
  /// \return false (with PCL_ERROR) for no samples, an empty view, or a class with no sample.
  bool train(const std::vector<TextonSample>& samples);

  /// \brief The same from precomputed responses (one vector of views per sample), e.g. tiles cut
  /// from one filtered photo so that each photo is filtered once. \return false as train() does.
  bool trainResponses(const std::vector<std::vector<ResponseImage>>& samples, const std::vector<std::string>& labels);

  /// \brief Responses of one image after the params' preprocessing (downsample, contrast, bank, Weber).
  ResponseImage responses(const GrayImage& image) const;
  /// \brief Fused texton histogram of a sample's views; empty before training or for an empty view.
  std::vector<float> histogram(const std::vector<GrayImage>& views) const;
  /// \brief Fused texton histogram of precomputed view responses; empty before training.
  std::vector<float> histogramOfResponses(const std::vector<ResponseImage>& views) const;
  /// \brief Labels a histogram by its nearest training histogram.
  TextonResult classifyHistogram(const std::vector<float>& histogram) const;
  /// \brief Labels a sample (views fused with params().fusion).
  TextonResult classify(const std::vector<GrayImage>& views) const;
  /// \brief Nearest texton of every pixel of the preprocessed image (its size is after downsampling).
  std::vector<int> textonMap(const GrayImage& image, int* width = nullptr, int* height = nullptr) const;

  /// \brief The dictionary.
  const TextonDictionary& dictionary() const { return dictionary_; }
  /// \brief One histogram per training sample.
  const std::vector<std::vector<float>>& trainingHistograms() const { return histograms_; }
  /// \brief Label of each training histogram.
  const std::vector<std::string>& trainingLabels() const { return labels_; }
  /// \brief True once trained or loaded.
  bool trained() const { return dictionary_.size() > 0 && !histograms_.empty(); }

  /// \brief Installs a model read from disk. \throws std::invalid_argument when sizes disagree.
  void setModel(std::vector<float> textons, int dims, std::vector<std::vector<float>> histograms,
                std::vector<std::string> labels);

  /// \brief Name used in PCL_ERROR messages.
  std::string getClassName() const { return "TextonClassifier"; }

 private:
  TextonParams params_;
  FilterBank bank_;
  TextonDictionary dictionary_;
  std::vector<std::vector<float>> histograms_;
  std::vector<std::string> labels_;
};

}  // namespace pcl_terrain::texton
