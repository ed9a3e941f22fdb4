#pragma once
// Files to samples: loading (errors named, not fatal), view grouping, the train/test splits,
// tiling of filtered photos so that each photo is filtered once.
#include <pcl_terrain/options/texton_options.h>
#include <pcl_terrain/apps/tool_shell.h>
#include <pcl_terrain/texton/dataset.h>
#include <pcl_terrain/texton/texton_classifier.h>

#include <cstdint>
#include <string>
#include <vector>

namespace pcl_terrain::texton::app {

using apps::ToolShell;
// The options live in the options layer (pcl_terrain/options) so that the Python module registers
// the same ones.
using options::addBoostOptions;
using options::addInputOptions;
using options::addPipelineOptions;
using options::applyMaxSide;
using options::BoostOptions;
using options::inputFromJson;
using options::InputOptions;
using options::PipelineOptions;
using options::resolveBoostParams;
using options::resolveParams;
using options::textonResultFields;
using options::toJson;

/// One sample's photos before filtering (several when it has views).
struct ImageSet {
  std::string label, name;
  std::vector<ColourImage> views;
};

/// One sample's filtered views.
struct MapSet {
  std::string label, name;
  std::vector<FeatureMaps> views;
};

/// Reports a failed file through the shell; e.what() is "file: reason" (ImageError, ModelError,
/// dataset errors) or a bare reason.
void reportError(ToolShell& shell, const std::string& file, const std::exception& e);

/// Loads and (with max_side) shrinks every entry, grouped into samples by (label, group) when
/// views is set. Unreadable files are reported as failures with their reason and left out.
std::vector<ImageSet> loadImageSets(ToolShell& shell, const std::vector<ImageEntry>& entries,
                                    const InputOptions& in);

/// The photos of DIR/<class>/... as loadImageSets loads them; class folders without a photo are
/// reported as failures. files: how many photos were found.
std::vector<ImageSet> loadClassDirectory(ToolShell& shell, const std::string& dir,
                                         const InputOptions& in, std::size_t* files = nullptr);

/// The photo files of INPUTS (files or directories, searched recursively); an input that names
/// none is reported as a failure.
std::vector<std::string> listInputs(ToolShell& shell, const std::vector<std::string>& inputs);

/// The photos of INPUTS as samples, grouped into views (<dir>/<sample>_<view>.*) when in.views.
std::vector<ImageSet> loadInputs(ToolShell& shell, const std::vector<std::string>& inputs,
                                 const InputOptions& in);

/// Filters every set with the classifier's preprocessing, then tiles (in.tile) and pairs tiles
/// (in.pair_tiles) into samples.
std::vector<MapSet> mapSets(const TextonClassifier& clf, const std::vector<ImageSet>& sets,
                            const InputOptions& in);

/// Tiles (and tile pairs) of the photos, as mapSets cuts maps, for methods that filter themselves.
std::vector<ImageSet> tileImageSets(const std::vector<ImageSet>& sets, const InputOptions& in,
                                    double downsample);

/// Which samples train and which test, as indices into Protocol::samples.
struct Split {
  std::vector<std::size_t> train, test;
  std::string name;  // "half", "alternate", "random seed 3"
};

/// The samples an evaluation uses and its splits of them.
struct Protocol {
  std::vector<ImageSet> samples;
  std::vector<Split> splits;
  bool photo_disjoint = true;  // false: train and test share photos (rates are inflated)
};

/// The seed's split: right halves train, left halves test (the same photos on both sides).
Protocol splitHalves(const std::vector<ImageSet>& sets);
/// Photo-disjoint: within each class, even-numbered samples train, odd-numbered test.
Protocol splitAlternate(std::vector<ImageSet> sets);
/// Photo-disjoint and class-balanced: pcl_terrain::texton::randomSplit of the samples with seeds
/// first_seed, first_seed + 1, ... (one split per repeat).
Protocol splitRandom(std::vector<ImageSet> sets, int train_per_class, std::uint32_t first_seed,
                     int repeats);

}  // namespace pcl_terrain::texton::app
