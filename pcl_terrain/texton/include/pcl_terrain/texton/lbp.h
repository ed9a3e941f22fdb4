#pragma once
/// \file lbp.h
/// \brief Rotation-invariant uniform LBP histograms (Ojala et al. 2002, riu2) and a 1-NN
/// chi-squared classifier: the classical baseline reported beside the textons.

#include <pcl_terrain/texton/colour_image.h>
#include <pcl_terrain/texton/texton_classifier.h>

#include <string>
#include <vector>

namespace pcl_terrain::texton {

/// \brief riu2 LBP histogram with P = 8 R bilinearly interpolated neighbours on a circle of radius
/// R [px] for each given radius (P + 2 bins each: uniform codes 0..P, one bin for all others),
/// over the pixels whose circle lies inside the image. Each radius is L1-normalised, the
/// concatenation is divided by the number of radii (sums to 1). Empty if no pixel fits.
std::vector<float> lbpHistogram(const GrayImage& image, const std::vector<int>& radii = {1, 2, 3});

/// \brief 1-NN over LBP histograms with chi-squared; views are averaged.
class LbpClassifier {
 public:
  /// \brief radii [px]; downsample: the same anti-aliased shrink factor (>= 1) as the textons use.
  explicit LbpClassifier(std::vector<int> radii = {1, 2, 3}, double downsample = 1.0)
      : radii_(std::move(radii)), downsample_(downsample) {}
  /// \brief Stores one histogram per sample. \return false for no samples or an empty view.
  bool train(const std::vector<TextonSample>& samples);
  /// \brief Averaged histogram of the views (each made gray: mean of R, G, B).
  std::vector<float> histogram(const std::vector<ColourImage>& views) const;
  /// \brief Nearest training sample's class and distances (chi-squared).
  TextonResult classify(const std::vector<ColourImage>& views) const;

 private:
  std::vector<int> radii_;
  double downsample_ = 1.0;
  std::vector<std::vector<float>> histograms_;
  std::vector<std::string> labels_;
};

}  // namespace pcl_terrain::texton
