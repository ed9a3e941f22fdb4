#pragma once
/// \file textonboost.h
/// \brief The TextonBoost baseline the seed compares with (seed section 5.4; Shotton et al.):
/// textons of a 17-D colour filter bank, texture-layout features on the texton map, JointBoost
/// per pixel; a whole photo is labelled by the vote of its pixels. Without the CRF of the
/// paper: the seed reports whole-image labels, which the vote gives directly.

#include <pcl_terrain/texton/colour_image.h>
#include <pcl_terrain/texton/feature_classifier.h>
#include <pcl_terrain/texton/joint_boost.h>
#include <pcl_terrain/texton/texton_dictionary.h>
#include <pcl_terrain/texton/texture_layout.h>
#include <pcl_terrain/texton/textonboost_settings.h>

#include <memory>
#include <string>
#include <vector>

namespace pcl_terrain::texton {

/// \brief Per-pixel class names of a photo; "" marks a pixel without a label (ignored in training).
struct LabelMap {
  int width = 0;                   ///< \brief columns [px], the photo's
  int height = 0;                  ///< \brief rows [px], the photo's
  std::vector<std::string> names;  ///< \brief class of each label index
  std::vector<int> index;  ///< \brief width * height label indices into names, -1 = unlabelled
};

/// \brief One training photo: a class for all of it, or a LabelMap for photos that mix surfaces.
struct TextonBoostSample {
  std::string label;  ///< \brief class of every pixel when pixels is empty
  ColourImage image;  ///< \brief the photo
  LabelMap pixels;    ///< \brief optional per-pixel classes (same size as image)
};

/// \brief Per-pixel result of a photo, at the classifier's working size (longer side <= max_side).
struct PixelLabels {
  int width = 0;                     ///< \brief columns [px] at the working size
  int height = 0;                    ///< \brief rows [px] at the working size
  std::vector<int> label;            ///< \brief class index (into classes) of every pixel
  std::vector<std::string> classes;  ///< \brief the classifier's classes, sorted
  std::vector<double> shares;        ///< \brief fraction of the classified pixels won by each class
};

/// \brief TextonBoost: textons + texture-layout features + JointBoost.
class TextonBoostClassifier {
 public:
  using Ptr = std::shared_ptr<TextonBoostClassifier>;
  using ConstPtr = std::shared_ptr<const TextonBoostClassifier>;

  /// \brief Classifier with the given settings. \throws std::invalid_argument for impossible ones.
  explicit TextonBoostClassifier(const TextonBoostSettings& params = TextonBoostSettings());

  /// \brief The settings.
  const TextonBoostSettings& settings() const { return settings_; }

  /// \brief Learns whitening, textons, then the boosted classifier from the training pixels of
  /// every sample (a grid of train_stride px). \return false (with PCL_ERROR) for no samples, an
  /// empty photo, a label map of the wrong size, or fewer than two classes.
  bool train(const std::vector<TextonBoostSample>& samples);

  /// \brief Class of every pixel (test_stride grid classified, the other pixels copy the nearest
  /// grid pixel) and the classes' shares. Empty before training or for an empty photo.
  PixelLabels labelPixels(const ColourImage& photo) const;
  /// \brief The whole photo: the class with most pixels; best_distance = 1 - its share, second_*
  /// likewise for the runner-up.
  TextonResult classify(const ColourImage& photo) const;
  /// \brief Views of one sample: the class with the largest summed pixel share over the views;
  /// distances are 1 - the mean share. Not ok when untrained, no views or an empty view.
  TextonResult classify(const std::vector<ColourImage>& views) const;

  /// \brief Texton of every pixel of the photo at the working size.
  std::vector<int> textonMap(const ColourImage& photo, int* width = nullptr,
                             int* height = nullptr) const;

  /// \brief True once trained or loaded.
  bool trained() const { return !learners_.empty(); }
  /// \brief Classes, sorted.
  const std::vector<std::string>& classes() const { return classes_; }
  /// \brief Whitening of the 17 responses: mean per dimension.
  const std::vector<float>& responseMean() const { return mean_; }
  /// \brief Whitening of the 17 responses: 1 / standard deviation per dimension.
  const std::vector<float>& responseScale() const { return scale_; }
  /// \brief The textons (whitened response space).
  const TextonDictionary& dictionary() const { return dictionary_; }
  /// \brief The features the learners use (WeakLearner::feature indexes this list).
  const std::vector<TextureLayoutFeature>& features() const { return features_; }
  /// \brief The weak learners, in boosting order.
  const std::vector<WeakLearner>& learners() const { return learners_; }
  /// \brief Seconds the last train() took (wall clock).
  double trainingSeconds() const { return training_seconds_; }

  /// \brief Installs a model read from disk. \throws std::invalid_argument when sizes disagree.
  void setModel(std::vector<std::string> classes, std::vector<float> mean, std::vector<float> scale,
                TextonDictionary dictionary, std::vector<TextureLayoutFeature> features,
                std::vector<WeakLearner> learners);

  /// \brief Name used in PCL_ERROR messages.
  std::string getClassName() const { return "TextonBoostClassifier"; }

 private:
  ColourImage workingSize(const ColourImage& photo) const;
  ResponseImage whitened(const ColourImage& small) const;
  TextonBoostSettings settings_;
  std::vector<std::string> classes_;
  std::vector<float> mean_, scale_;
  TextonDictionary dictionary_;
  std::vector<TextureLayoutFeature> features_;
  std::vector<WeakLearner> learners_;
  double training_seconds_ = 0.0;
};

}  // namespace pcl_terrain::texton
