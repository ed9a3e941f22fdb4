#pragma once
/// \file texton_features.h
/// \brief From a photo to its feature vector: per-pixel maps (filter responses per scale, blurred
/// colour planes), the learned dictionaries (textons per scale, colour textons), and the vector
/// [colour histogram | texton histogram per scale | VLAD per scale] of a photo or a crop of it.

#include <pcl_terrain/texton/colour_image.h>
#include <pcl_terrain/texton/filter_bank.h>
#include <pcl_terrain/texton/texton_dictionary.h>
#include <pcl_terrain/texton/texton_settings.h>

#include <string>
#include <vector>

namespace pcl_terrain::texton {

/// \brief Everything per pixel that a feature needs, computed once per photo so that its patches
/// and tiles are crops of it (each photo is filtered once).
struct FeatureMaps {
  int width = 0;   ///< \brief columns of the photo after TextonSettings::downsample [px]
  int height = 0;  ///< \brief rows of the photo after TextonSettings::downsample [px]
  std::vector<double> scales;  ///< \brief factor of each texture map relative to width x height
  std::vector<ResponseImage>
      texture;  ///< \brief filter responses per scale (about width / scale wide)
  /// \brief Per pixel (width x height): weighted intensity and the two chroma values of the blurred
  /// colour planes; empty when colour features are off.
  ResponseImage colour;

  /// \brief True when there is no texture map.
  bool empty() const { return texture.empty() || texture[0].pixels() == 0; }
};

/// \brief The rectangle [x0, x0 + w) x [y0, y0 + h) [px at maps.width x maps.height] of every
/// map; at scale s the rectangle is [floor(x0 / s), ceil((x0 + w) / s)), clipped, at least one
/// pixel.
FeatureMaps cropMaps(const FeatureMaps& maps, int x0, int y0, int w, int h);

/// \brief The dictionaries and the feature of a photo.
class TextonFeatures {
 public:
  /// \brief Features with the given settings. \throws std::invalid_argument for impossible ones.
  explicit TextonFeatures(const TextonSettings& params = TextonSettings());

  /// \brief The settings.
  const TextonSettings& settings() const { return settings_; }
  /// \brief The filter bank.
  const FilterBank& bank() const { return bank_; }

  /// \brief Maps of a colour photo: downsample, gray (mean of R, G, B) -> per scale: shrink,
  /// contrast normalisation, bank, Weber; colour planes in settings().colour, blurred.
  FeatureMaps maps(const ColourImage& photo) const;
  /// \brief Maps of a gray photo (its chroma is zero; no colour conversion is spent on it).
  FeatureMaps maps(const GrayImage& photo) const;

  /// \brief Learns the texton dictionaries (per scale; per class when textons_per_class > 0,
  /// sorted class order) and the colour textons from samples_per_image random pixels of every map.
  /// \return false (with PCL_ERROR) for no maps, empty or foreign maps, or a missing label.
  bool learn(const std::vector<const FeatureMaps*>& maps, const std::vector<std::string>& labels);
  /// \brief True once learned or loaded.
  bool trained() const { return !texture_.empty() && texture_[0].size() > 0; }

  /// \brief The feature of maps (or of a crop of them); empty before learning or for foreign maps.
  std::vector<float> feature(const FeatureMaps& maps) const;
  /// \brief One feature for several views: histogram blocks fused with settings().fusion (each
  /// block renormalised to its weight), VLAD blocks averaged (a minimum or difference of signed
  /// residuals means nothing). One view is returned unchanged.
  std::vector<float> fuse(const std::vector<std::vector<float>>& views) const;

  /// \brief Length of a feature.
  int featureDims() const;
  /// \brief Histogram entries at the start of a feature (colour, then texture per scale); the rest
  /// is VLAD.
  int histogramDims() const;

  /// \brief Texton dictionary of each scale.
  const std::vector<TextonDictionary>& textureDictionaries() const { return texture_; }
  /// \brief Colour textons (3 values each); empty without colour.
  const TextonDictionary& colourDictionary() const { return colour_; }
  /// \brief Installs dictionaries read from a model file.
  /// \throws std::invalid_argument when their number or dimensions do not fit the settings.
  void setDictionaries(std::vector<TextonDictionary> texture, TextonDictionary colour);

  /// \brief Name used in PCL_ERROR messages.
  std::string getClassName() const { return "TextonFeatures"; }

 private:
  FeatureMaps mapsOfGray(const GrayImage& gray) const;
  TextonSettings settings_;
  FilterBank bank_;
  std::vector<TextonDictionary> texture_;
  TextonDictionary colour_;
};

}  // namespace pcl_terrain::texton
