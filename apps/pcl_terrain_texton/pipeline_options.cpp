#include "pipeline_options.h"

#include <stdexcept>

namespace pcl_terrain::texton::app {
namespace {

bool onOff(const std::string& v, const char* name) {
  if (v == "on") return true;
  if (v == "off") return false;
  throw std::invalid_argument(std::string("--") + name + " must be on or off");
}

}  // namespace

void addPipelineOptions(CLI::App* cmd, PipelineOptions& o) {
  const TextonParams d;
  cmd->add_option("--preset", o.preset,
                  "default (best measured: seed15, contrast+Weber, 100 shared textons, hard, intersection) or seed "
                  "(the thesis: seed15, no normalisation, downsample 4, 100 shared textons, soft bins, intersection)")
      ->check(CLI::IsMember({"default", "seed"}))
      ->capture_default_str();
  cmd->add_option("--bank", o.bank, "filter bank: seed15, lm, schmid, mr8 [preset]")
      ->check(CLI::IsMember({"seed15", "lm", "schmid", "mr8"}));
  cmd->add_option("--bins", o.bins, "hard or soft (eq. 5.2 over --soft-neighbours) [preset]")
      ->check(CLI::IsMember({"hard", "soft"}));
  cmd->add_option("--distance", o.distance, "euclidean, intersection, chi2 [preset]")
      ->check(CLI::IsMember({"euclidean", "intersection", "chi2"}));
  cmd->add_option("--fusion", o.fusion, "multi-view fusion: average, minimum, subtraction [average]")
      ->check(CLI::IsMember({"average", "minimum", "subtraction"}));
  cmd->add_option("--downsample", o.downsample, "anti-aliased shrink factor >= 1 applied before filtering [preset: 1, seed: 4]");
  cmd->add_option("--samples", o.samples, "random pixels per training image for k-means [1000]");
  cmd->add_option("--textons", o.textons, "shared dictionary size (used when --textons-per-class 0) [100]");
  cmd->add_option("--textons-per-class", o.textons_per_class, "k-means per class, concatenated; 0 = one shared dictionary of --textons [0]");
  cmd->add_option("--iterations", o.iterations, "k-means iteration cap [30]");
  cmd->add_option("--soft-neighbours", o.soft_neighbours, "nearest textons sharing a pixel's soft vote [8]");
  cmd->add_option("--seed", o.seed, "seed of pixel sampling and k-means++ [1]");
  cmd->add_option("--weber", o.weber, "Weber contrast normalisation of responses: on/off [preset: on, seed: off]")
      ->check(CLI::IsMember({"on", "off"}));
  cmd->add_option("--contrast", o.contrast, "zero-mean unit-variance image normalisation: on/off [preset: on, seed: off]")
      ->check(CLI::IsMember({"on", "off"}));
  cmd->add_option("--mr8-abs-edge", o.mr8_abs, "MR8: |edge| before the max over orientations: on/off [on]")
      ->check(CLI::IsMember({"on", "off"}));
  (void)d;
}

void addInputOptions(CLI::App* cmd, InputOptions& in) {
  cmd->add_option("--max-side", in.max_side, "shrink each photo (anti-aliased) so its longer side is at most this [px]; 0 = off")
      ->capture_default_str();
  cmd->add_option("--tile", in.tile, "cut each filtered image into tiles of this size [px after --downsample]; 0 = whole image")
      ->capture_default_str();
  cmd->add_flag("--views", in.views, "files named <sample>_<view>.<ext> in one class folder are views of one sample");
  cmd->add_flag("--pair-tiles", in.pair_tiles, "consecutive tiles of one image form one two-view sample (pseudo-views)");
}

TextonParams resolveParams(const PipelineOptions& o) {
  TextonParams p = o.preset == "seed" ? TextonParams::seedRecipe() : TextonParams();
  if (!o.bank.empty()) p.bank = bankTypeFromString(o.bank);
  if (!o.bins.empty()) p.bins = binModeFromString(o.bins);
  if (!o.distance.empty()) p.distance = distanceTypeFromString(o.distance);
  if (!o.fusion.empty()) p.fusion = fusionFromString(o.fusion);
  if (o.downsample >= 0) p.downsample = o.downsample;
  if (o.samples >= 0) p.samples_per_image = o.samples;
  if (o.textons >= 0) p.textons = o.textons;
  if (o.textons_per_class >= 0) p.textons_per_class = o.textons_per_class;
  if (o.iterations >= 0) p.kmeans_iterations = o.iterations;
  if (o.soft_neighbours >= 0) p.soft_neighbours = o.soft_neighbours;
  if (o.seed >= 0) p.seed = static_cast<std::uint32_t>(o.seed);
  if (!o.weber.empty()) p.weber = onOff(o.weber, "weber");
  if (!o.contrast.empty()) p.normalise_contrast = onOff(o.contrast, "contrast");
  if (!o.mr8_abs.empty()) p.mr8_abs_edge = onOff(o.mr8_abs, "mr8-abs-edge");
  p.validate();
  return p;
}

nlohmann::json toJson(const InputOptions& in) {
  return {{"max_side", in.max_side}, {"tile", in.tile}, {"views", in.views}, {"pair_tiles", in.pair_tiles}};
}

InputOptions inputFromJson(const nlohmann::json& j) {
  InputOptions in;
  in.max_side = j.value("max_side", 0);
  in.tile = j.value("tile", 0);
  in.views = j.value("views", false);
  in.pair_tiles = j.value("pair_tiles", false);
  return in;
}

}  // namespace pcl_terrain::texton::app
