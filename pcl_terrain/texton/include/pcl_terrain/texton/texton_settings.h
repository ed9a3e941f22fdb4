#pragma once
/// \file texton_settings.h
/// \brief Every setting of the texton pipeline, the default (best measured on real outdoor
/// photos), the previous gray default and the seed's recipe.

#include <pcl_terrain/texton/colour_space.h>
#include <pcl_terrain/texton/feature_classifier.h>
#include <pcl_terrain/texton/filter_bank.h>
#include <pcl_terrain/texton/histogram_distance.h>
#include <pcl_terrain/texton/texton_histogram.h>
#include <pcl_terrain/texton/view_fusion.h>

#include <nlohmann/json.hpp>

#include <cstdint>
#include <vector>

namespace pcl_terrain::texton {

/// \brief The pipeline's named settings: Default (the best measured on real outdoor photos), Gray
/// (issue 7's gray-histogram default, TextonSettings::grayHistogram()), Seed (the thesis,
/// TextonSettings::seedRecipe()).
enum class TextonPreset { Default, Gray, Seed };

/// \brief The preset names of --preset and the Python keywords.
constexpr auto enumNameTable(TextonPreset) {
  return makeEnumNames<TextonPreset>("preset", "?", {"default", "gray", "seed"});
}

/// \brief Pipeline settings. The defaults are the variant that measured best on photo-disjoint
/// splits of real outdoor ground photos (docs/TEXTON.md, deep_pavements_dev): Lab colour textons
/// beside 128 gray seed15 textons, their histograms and the textons' VLAD residuals, linear SVMs
/// on the chi-squared kernel map. grayHistogram() is the previous default (issue 7),
/// seedRecipe() the thesis.
struct TextonSettings {
  // --- image and filters
  /// \brief filter bank (run on the gray image: mean of R, G, B)
  BankType bank = BankType::Seed15;
  bool mr8_abs_edge = true;        ///< \brief MR8: |edge| before the max over orientations
  bool normalise_contrast = true;  ///< \brief zero mean, unit variance per image before filtering
  bool weber = true;               ///< \brief Weber contrast normalisation of the responses
  double downsample = 1.0;  ///< \brief anti-aliased shrink factor of the photo, >= 1 (seed: 4)
  /// \brief Texture scales: each entry s >= 1 filters the photo shrunk by a further factor s and
  /// adds its own textons (and VLAD block); {1} is one scale.
  std::vector<double> scales{1.0};

  // --- colour
  /// \brief space of the colour textons; Gray turns colour features off
  ColourSpace colour = ColourSpace::Lab;
  int colour_textons = 32;  ///< \brief k-means colour textons; 0 turns colour features off
  /// \brief [px] Gaussian blur of the colour planes before quantisation
  double colour_sigma = 2.0;
  /// \brief weight of the intensity plane against the two chroma planes
  double colour_intensity_weight = 0.5;
  /// \brief sum of the colour histogram in the feature (texture histograms sum to 1)
  double colour_weight = 0.5;

  // --- textons
  /// \brief random pixels per training image for k-means (seed: 1000)
  int samples_per_image = 1000;
  /// \brief shared dictionary size per scale when textons_per_class == 0 (seed: 100)
  int textons = 128;
  /// \brief > 0: k-means per class, dictionaries concatenated (VZ); 0: one shared dictionary
  int textons_per_class = 0;
  int kmeans_iterations = 30;  ///< \brief Lloyd iteration cap
  /// \brief seed of pixel and patch sampling, k-means++ and the SVM's visiting order
  std::uint32_t seed = 1;
  BinMode bins = BinMode::Hard;  ///< \brief hard counts or eq. 5.2 soft bins
  int soft_neighbours = 8;       ///< \brief k of the soft bins (seed: 8)
  /// \brief Add each scale's VLAD block (per-texton sums of residuals to the texton, signed square
  /// root, L2-normalised; Jegou et al. 2010) to the histograms. Needs classifier Svm.
  bool vlad = true;

  // --- classifier
  ClassifierType classifier = ClassifierType::Svm;   ///< \brief nn (the seed's), ncm or svm
  DistanceType distance = DistanceType::ChiSquared;  ///< \brief nn/ncm histogram distance
  KernelType svm_kernel = KernelType::Chi2;  ///< \brief kernel the SVM's feature map approximates
  double svm_c = 10.0;                       ///< \brief SVM cost of margin violations (> 0)
  Fusion fusion = Fusion::Average;           ///< \brief multi-view fusion of the histograms

  // --- patches and tiles
  /// \brief [px after downsample] > 0: each single-view training photo gives patches_per_image
  /// random patch x patch samples, and classify() labels a photo by the summed class distances of
  /// its patch x patch tiles (stride patch / 2). 0: whole photos.
  int patch = 0;
  int patches_per_image = 8;  ///< \brief training patches drawn per photo when patch > 0

  /// \brief The thesis: 19x19 bank with 15 responses on gray, no contrast or Weber normalisation,
  /// 1/4 downsampling, 1000 pixels per image, 100 shared textons, 8-neighbour soft bins,
  /// histogram intersection, 1-NN, averaged views; no colour, no VLAD.
  static TextonSettings seedRecipe();
  /// \brief The default of issue 7, before colour: gray seed15 with contrast and Weber
  /// normalisation, 100 shared textons, hard counts, histogram intersection, 1-NN.
  static TextonSettings grayHistogram();
  /// \brief The settings of a preset.
  static TextonSettings preset(TextonPreset preset);

  /// \brief True when colour textons are part of the feature.
  bool usesColour() const { return colour != ColourSpace::Gray && colour_textons > 0; }
  /// \brief Throws std::invalid_argument naming the first impossible field.
  void validate() const;
};

/// \brief Serialises every field by name.
void to_json(nlohmann::json& j, const TextonSettings& p);
/// \brief Reads the fields written by to_json; missing fields keep the values p already has.
/// \throws std::invalid_argument or nlohmann::json::exception for bad values.
void from_json(const nlohmann::json& j, TextonSettings& p);

}  // namespace pcl_terrain::texton
