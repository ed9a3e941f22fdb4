#pragma once
/// \file textonboost_settings.h
/// \brief Settings of the TextonBoost baseline (Shotton et al., ECCV 2006 / IJCV 2009): textons of
/// Winn's 17-D colour filter bank, texture-layout features, JointBoost.

#include <nlohmann/json.hpp>

#include <cstdint>

namespace pcl_terrain::texton {

/// \brief TextonBoost settings. Shotton et al. used 400 textons, 5000 rounds and 320 x 213 px
/// images; these defaults are scaled down so that 200 training photos train in 15-30 s on one
/// core (measured on deep_pavements_dev; docs/TEXTON.md gives the times beside the rates).
struct TextonBoostSettings {
  /// \brief [px] photos are shrunk (anti-aliased) so that their longer side is at most this
  int max_side = 160;
  int textons = 64;             ///< \brief k-means textons of the whitened 17-D responses
  int samples_per_image = 500;  ///< \brief random pixels per training photo for k-means
  int kmeans_iterations = 20;   ///< \brief Lloyd iteration cap
  int rounds = 300;             ///< \brief boosting rounds (weak learners)
  /// \brief random texture-layout features whose values are precomputed for training
  int pool = 1000;
  /// \brief pool features tried per round (Shotton's random feature fraction)
  int candidates = 60;
  /// \brief quantisation levels of a feature value (thresholds between them), 2..256
  int levels = 32;
  int box = 40;  ///< \brief [px at max_side] rectangle corners lie within +-box of the pixel
  int train_stride = 6;  ///< \brief [px] grid spacing of the training pixels
  /// \brief [px] grid spacing of the pixels that are classified (the rest copy the nearest)
  int test_stride = 2;
  /// \brief seed of pixel sampling, k-means++, the feature pool and the candidates
  std::uint32_t seed = 1;

  /// \brief Throws std::invalid_argument naming the first impossible field.
  void validate() const;
};

/// \brief Serialises every field by name.
void to_json(nlohmann::json& j, const TextonBoostSettings& p);
/// \brief Reads the fields of to_json; missing ones keep their values. \throws
/// std::invalid_argument.
void from_json(const nlohmann::json& j, TextonBoostSettings& p);

}  // namespace pcl_terrain::texton
