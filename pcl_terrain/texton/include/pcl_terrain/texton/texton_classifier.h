#pragma once
/// \file texton_classifier.h
/// \brief Texton terrain classifier: learn dictionaries and a classifier from labelled photos,
/// then label new samples (one or several views, optionally by the vote of their tiles)
/// (seed, chapter 5; the colour, VLAD and SVM departures are in docs/TEXTON.md).

#include <pcl_terrain/texton/colour_image.h>
#include <pcl_terrain/texton/feature_classifier.h>
#include <pcl_terrain/texton/texton_features.h>
#include <pcl_terrain/texton/texton_settings.h>

#include <memory>
#include <string>
#include <vector>

namespace pcl_terrain::texton {

/// \brief One labelled sample: one photo, or several views of the same patch of ground.
struct TextonSample {
  std::string label;  ///< \brief class name
  std::vector<ColourImage>
      views;  ///< \brief at least one photo (a GrayImage converts to three equal planes)
};

/// \brief Texton features + FeatureClassifier.
class TextonClassifier {
 public:
  using Ptr = std::shared_ptr<TextonClassifier>;
  using ConstPtr = std::shared_ptr<const TextonClassifier>;

  /// \brief Classifier with the given settings. \throws std::invalid_argument for impossible ones.
  explicit TextonClassifier(const TextonSettings& params = TextonSettings());

  /// \brief The settings.
  const TextonSettings& settings() const { return settings_; }
  /// \brief Changes the nn/ncm distance; safe after training because the stored features do not
  /// depend on it (bins and fusion do, so they have no setter). No effect on an SVM.
  void setDistance(DistanceType d);

  /// \brief Learns the dictionaries from all samples' views, then the classifier from one fused
  /// feature per sample (or patches_per_image random patches per single-view sample when
  /// settings().patch > 0). \return false (with PCL_ERROR) for no samples, an empty view, or a
  /// classifier that cannot train.
  bool train(const std::vector<TextonSample>& samples);
  /// \brief The same from precomputed maps (one vector of views per sample), e.g. tiles cut from
  /// one filtered photo so that each photo is filtered once. \return false as train() does.
  bool trainMaps(const std::vector<std::vector<FeatureMaps>>& samples,
                 const std::vector<std::string>& labels);

  /// \brief Per-pixel maps of a photo after the params' preprocessing.
  FeatureMaps maps(const ColourImage& photo) const { return features_.maps(photo); }
  /// \brief The same for a gray photo.
  FeatureMaps maps(const GrayImage& photo) const { return features_.maps(photo); }
  /// \brief Fused feature of a sample's views; empty before training or for an empty view.
  std::vector<float> feature(const std::vector<ColourImage>& views) const;
  /// \brief Fused feature of precomputed view maps; empty before training.
  std::vector<float> featureOfMaps(const std::vector<FeatureMaps>& views) const;
  /// \brief Labels a feature.
  TextonResult classifyFeature(const std::vector<float>& feature) const;
  /// \brief Labels a sample (views fused with settings().fusion; with settings().patch > 0 and one
  /// view, by the summed class distances of the view's tiles).
  TextonResult classify(const std::vector<ColourImage>& views) const;
  /// \brief The same from precomputed maps.
  TextonResult classifyMaps(const std::vector<FeatureMaps>& views) const;
  /// \brief Nearest texton (first scale) of every pixel of the preprocessed photo (its size is
  /// after downsampling).
  std::vector<int> textonMap(const ColourImage& photo, int* width = nullptr,
                             int* height = nullptr) const;

  /// \brief The dictionaries and feature extraction.
  const TextonFeatures& features() const { return features_; }
  /// \brief The first scale's texton dictionary.
  const TextonDictionary& dictionary() const;
  /// \brief The trained classifier.
  const FeatureClassifier& classifier() const { return classifier_; }
  /// \brief True once trained or loaded.
  bool trained() const { return features_.trained() && classifier_.trained(); }

  /// \brief Installs a model read from disk. \throws std::invalid_argument when sizes disagree.
  void setModel(std::vector<TextonDictionary> texture, TextonDictionary colour,
                FeatureClassifier classifier);

  /// \brief Name used in PCL_ERROR messages.
  std::string getClassName() const { return "TextonClassifier"; }

 private:
  TextonSettings settings_;
  TextonFeatures features_;
  FeatureClassifier classifier_;
};

/// \brief The classifier settings that params implies (type, distance, kernel, C, seed).
FeatureClassifierSettings classifierSettings(const TextonSettings& params);

/// \brief Top-left corners of the tile x tile tiles [px] of a w x h image at the given stride,
/// row by row; the tile is clipped to the image, so a small image gives one tile at (0, 0).
std::vector<std::pair<int, int>> tileGrid(int w, int h, int tile, int stride);

}  // namespace pcl_terrain::texton
