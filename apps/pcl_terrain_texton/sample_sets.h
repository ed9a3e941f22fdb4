#pragma once
// Files to samples: loading (errors named, not fatal), view grouping, the seed's half split,
// tiling of filtered images so that each photo is filtered once.
#include "pipeline_options.h"

#include <pcl_terrain/texton/dataset.h>
#include <pcl_terrain/texton/texton_classifier.h>

#include <string>
#include <vector>

namespace pcl_terrain::texton::app {

/// One sample's images before filtering (several when it has views).
struct ImageSet {
  std::string label, name;
  std::vector<GrayImage> views;
};

/// One sample's filtered views.
struct ResponseSet {
  std::string label, name;
  std::vector<ResponseImage> views;
};

/// Loads and (with max_side) shrinks every entry, grouped into samples by (label, group) when
/// views is set. Unreadable files are reported on stderr with their reason and counted in failures.
std::vector<ImageSet> loadImageSets(const std::vector<ImageEntry>& entries, const InputOptions& in, int& failures);

/// Filters every set with the classifier's preprocessing, then tiles (in.tile) and pairs tiles
/// (in.pair_tiles) into samples.
std::vector<ResponseSet> filterSets(const TextonClassifier& clf, const std::vector<ImageSet>& sets, const InputOptions& in);

/// The seed's split: right halves train, left halves test.
void splitHalves(const std::vector<ImageSet>& sets, std::vector<ImageSet>& train, std::vector<ImageSet>& test);
/// Sample-disjoint split: within each class, even-numbered samples train, odd-numbered test.
void splitAlternate(const std::vector<ImageSet>& sets, std::vector<ImageSet>& train, std::vector<ImageSet>& test);

/// Tiles (and tile pairs) of gray images, as filterSets cuts responses, for the LBP baseline.
std::vector<ImageSet> tileImageSets(const std::vector<ImageSet>& sets, const InputOptions& in, double downsample);

}  // namespace pcl_terrain::texton::app
