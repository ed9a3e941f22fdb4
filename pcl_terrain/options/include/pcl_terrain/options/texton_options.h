#pragma once
/// \file texton_options.h
/// \brief Every option of pcl_terrain_texton's pipeline (preset, bank, colour, textons,
/// classifier), of TextonBoost and of the input protocol, registered once for the tool and for the
/// Python module, so both take the same names, defaults and checks.
#include <pcl_terrain/options/cli_fwd.h>
#include <pcl_terrain/texton/colour_image.h>
#include <pcl_terrain/texton/feature_classifier.h>
#include <pcl_terrain/texton/texton_settings.h>
#include <pcl_terrain/texton/textonboost_settings.h>

#include <nlohmann/json.hpp>

#include <string>
#include <utility>
#include <vector>

namespace pcl_terrain::options {

using texton::TextonBoostSettings;
using texton::TextonSettings;

/// How files become samples (stored in the model's "tool" block so classify repeats it).
struct InputOptions {
  int max_side = 0;    // [px] shrink each photo so its longer side is at most this; 0 = off
  int tile = 0;        // [px] cut each (filtered) image into tile x tile samples; 0 = whole image
  bool views = false;  // files <stem>_<n>.* of one folder are views of one sample
  bool pair_tiles = false;  // consecutive tiles of one image form a two-view sample (pseudo-views)
};

/// Pipeline options as strings/values before validation; empty / negative = the preset's.
struct PipelineOptions {
  std::string preset = "default";
  std::string bank, bins, distance, fusion, colour, classifier, svm_kernel, scales;
  double downsample = -1, colour_weight = -1, colour_sigma = -1, svm_c = -1;
  int samples = -1, textons = -1, textons_per_class = -1, iterations = -1, soft_neighbours = -1;
  int colour_textons = -1, patch = -1, patches = -1;
  long long seed = -1;
  std::string weber, contrast, mr8_abs, vlad;  // "on"/"off" or empty = preset's
};

/// TextonBoost options (--method textonboost); negative = the default.
struct BoostOptions {
  int max_side = -1, textons = -1, rounds = -1, pool = -1, candidates = -1, box = -1,
      train_stride = -1, test_stride = -1;
  long long seed = -1;
};

/// Adds --tb-rounds, --tb-textons, ... to cmd.
void addBoostOptions(CLI::App* cmd, BoostOptions& o);
/// The TextonBoost defaults with the explicit options applied. Throws std::invalid_argument.
TextonBoostSettings resolveBoostParams(const BoostOptions& o);

/// Adds --preset, --bank, ... to cmd.
void addPipelineOptions(CLI::App* cmd, PipelineOptions& o);
/// Adds --max-side, --tile, --views, --pair-tiles to cmd.
void addInputOptions(CLI::App* cmd, InputOptions& in);
/// The preset with the explicit options applied. Throws std::invalid_argument naming the option.
TextonSettings resolveParams(const PipelineOptions& o);

nlohmann::json toJson(const InputOptions& in);
InputOptions inputFromJson(const nlohmann::json& j);

/// \brief Shrinks img (anti-aliased, every plane) so that its longer side is at most
/// in.max_side [px]; unchanged when max_side is 0 or the image is small enough.
void applyMaxSide(const InputOptions& in, texton::ColourImage& img);

/// \brief The fields a texton-classify/1 record gives a classified sample: status "ok", label,
/// best_distance, second_label, second_distance (null when not finite) and distance (what the
/// distances measure: the nn/ncm histogram distance, or "svm" for minus the decision value).
nlohmann::json textonResultFields(const texton::TextonResult& r, const TextonSettings& params);

/// \brief What a script's keywords set: the pipeline and the input options.
struct TextonKeywordOptions {
  TextonSettings params;  ///< \brief the preset with the given options applied (validated)
  InputOptions input;     ///< \brief max_side only: tiles and views are the caller's arrays
};

/// \brief The pipeline (and --max-side) from (option name, value) pairs as a script gives them:
/// preset="seed", textons=64, colour="opponent", max_side=256 (parseKeywords' names and values).
/// Throws std::invalid_argument with the tool's message, also for tile, views and pair_tiles,
/// which a script does with its own arrays.
TextonKeywordOptions textonOptionsFromKeywords(
    const std::vector<std::pair<std::string, std::string>>& keywords);

}  // namespace pcl_terrain::options
