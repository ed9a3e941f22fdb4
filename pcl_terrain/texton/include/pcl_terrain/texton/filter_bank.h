#pragma once
/// \file filter_bank.h
/// \brief The four filter banks (seed 19x19/15, LM 48, Schmid 13, MR8 from RFS 38) and their
/// per-pixel response vectors, with optional Weber contrast normalisation.

#include <pcl_terrain/common/enum_names.h>
#include <pcl_terrain/texton/convolution.h>
#include <pcl_terrain/texton/filter_kernel.h>
#include <pcl_terrain/texton/gray_image.h>
#include <pcl_terrain/texton/texton_kernel.h>

#include <memory>
#include <string>
#include <vector>

namespace pcl_terrain::texton {

/// \brief Which bank.
enum class BankType {
  /// 19x19 support, 15 filters: 6 orientations x {edge, bar} at sigma 1, Gaussian sigma 2, LoG
  /// sigma 1 and 2
  Seed15,
  LM,      ///< Leung-Malik (LML), 49x49, 48 filters
  Schmid,  ///< Schmid, 49x49, 13 isotropic filters
  MR8      ///< RFS 38 filters reduced to 8 maximum responses (rotation invariant)
};

/// \brief The filter bank names of --bank and model files.
constexpr auto enumNameTable(BankType) {
  return makeEnumNames<BankType>("filter bank", "?", {"seed15", "lm", "schmid", "mr8"});
}

/// \brief A bank of 2-D filters and the reduction from filter outputs to the response vector.
class FilterBank {
 public:
  /// \brief Builds the bank. mr8_abs_edge: take |edge| before the max over orientations (MR8 only),
  /// which makes MR8 invariant to a 90 degree rotation; the VGG code does not.
  explicit FilterBank(BankType type = BankType::Seed15, bool mr8_abs_edge = true);

  /// \brief The bank's type.
  BankType type() const { return type_; }
  /// \brief Whether MR8 takes |edge| before the max.
  bool mr8AbsEdge() const { return mr8_abs_edge_; }
  /// \brief The filters as defined (unnormalised supports kept whole: 19 or 49 px).
  const std::vector<Kernel>& kernels() const { return kernels_; }
  /// \brief Length of a pixel's response vector: 15, 48, 13 or 8.
  int responseCount() const;
  /// \brief Largest filter support [px].
  int support() const;

  /// \brief Filters image (ideally already contrast-normalised) and returns the response vectors.
  /// weber: F <- F log(1 + L / 0.03) / L with L = |F|_2 per pixel (VZ's im2filter_response).
  /// The FFT filters' spectra are cached per image size (the last kCachedSizes sizes; copies of
  /// the bank share the cache, which is thread-safe); each filter output is reduced into the
  /// response vector as soon as it exists (MR8's max over orientations included) instead of
  /// keeping every output image. kernel: the SIMD implementation (results are bit-identical for
  /// all).
  ResponseImage apply(const GrayImage& image, bool weber,
                      TextonKernel kernel = TextonKernel::Auto) const;

  /// \brief The same responses by the path before the speed work (filterAll(): every filter's
  /// output kept, one kernel transform per FFT pair). Kept as the benchmark baseline and the
  /// tests' reference for apply(); equal to it within float rounding.
  ResponseImage applyLegacy(const GrayImage& image, bool weber) const;

  /// \brief Every filter's raw output, in kernels() order. Filters whose plan costs more than
  /// kFftThreshold multiply-adds per pixel go through the FFT (exact, uncropped), the rest
  /// through their ConvolutionPlan.
  std::vector<GrayImage> filterAll(const GrayImage& image) const;

  /// \brief Per-pixel cost [multiply-adds] above which a filter is applied through the FFT.
  static constexpr int kFftThreshold = 256;
  /// \brief Image sizes whose FFT kernel spectra apply() keeps (32 MB per size for MR8 at 500x500).
  static constexpr int kCachedSizes = 2;

 private:
  BankType type_ = BankType::Seed15;
  bool mr8_abs_edge_ = true;
  std::vector<Kernel> kernels_;
  std::vector<ConvolutionPlan> plans_;
  struct SpectrumCache;
  std::shared_ptr<SpectrumCache> cache_;
};

/// \brief Weber contrast normalisation of every pixel's response vector, in place (see
/// FilterBank::apply).
void weberNormalise(ResponseImage& responses);

}  // namespace pcl_terrain::texton
