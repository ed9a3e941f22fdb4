#pragma once
/// \file texton_params.h
/// \brief Every setting of the texton pipeline, the default (best measured) and the seed's recipe.

#include <pcl_terrain/texton/filter_bank.h>
#include <pcl_terrain/texton/histogram_distance.h>
#include <pcl_terrain/texton/texton_histogram.h>
#include <pcl_terrain/texton/view_fusion.h>

#include <nlohmann/json.hpp>

#include <cstdint>

namespace pcl_terrain::texton {

/// \brief Pipeline settings. Defaults are the variant that measured best on the real photos
/// (docs/TEXTON.md, mean single-view rate over three protocols): seed15 bank, contrast and Weber
/// normalisation, 100 shared textons, hard counts, histogram intersection. seedRecipe() is the
/// thesis's recipe (no normalisation, soft bins).
struct TextonParams {
  BankType bank = BankType::Seed15;       ///< \brief filter bank
  bool mr8_abs_edge = true;               ///< \brief MR8: |edge| before the max over orientations
  bool normalise_contrast = true;         ///< \brief zero mean, unit variance per image before filtering
  bool weber = true;                      ///< \brief Weber contrast normalisation of the responses
  double downsample = 1.0;                ///< \brief anti-aliased shrink factor, >= 1 (seed: 4)
  int samples_per_image = 1000;           ///< \brief random pixels per training image for k-means (seed: 1000)
  int textons = 100;                      ///< \brief shared dictionary size when textons_per_class == 0 (seed: 100)
  int textons_per_class = 0;              ///< \brief > 0: k-means per class, dictionaries concatenated (VZ); 0: one shared dictionary
  int kmeans_iterations = 30;             ///< \brief Lloyd iteration cap
  std::uint32_t seed = 1;                 ///< \brief seed of pixel sampling and k-means++
  BinMode bins = BinMode::Hard;           ///< \brief hard counts or eq. 5.2 soft bins
  int soft_neighbours = 8;                ///< \brief k of the soft bins (seed: 8)
  DistanceType distance = DistanceType::Intersection;  ///< \brief nearest-neighbour distance
  Fusion fusion = Fusion::Average;        ///< \brief multi-view fusion

  /// \brief The thesis: 19x19 bank with 15 responses, no contrast or Weber normalisation,
  /// 1/4 downsampling, 1000 pixels per image, 100 shared textons, 8-neighbour soft bins,
  /// histogram intersection, averaged views.
  static TextonParams seedRecipe();

  /// \brief Throws std::invalid_argument naming the first impossible value.
  void validate() const;
};

/// \brief Serialises every field by name.
void to_json(nlohmann::json& j, const TextonParams& p);
/// \brief Reads the fields written by to_json; missing fields keep their defaults.
/// \throws std::invalid_argument or nlohmann::json::exception for bad values.
void from_json(const nlohmann::json& j, TextonParams& p);

}  // namespace pcl_terrain::texton
