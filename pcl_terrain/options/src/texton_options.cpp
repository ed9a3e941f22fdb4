#include <pcl_terrain/options/texton_options.h>

#include <pcl_terrain/options/keyword_options.h>

#include <pcl_terrain/common/number_text.h>
#include <pcl_terrain/texton/preprocess.h>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>

#include <sstream>
#include <stdexcept>

namespace pcl_terrain::options {

using namespace texton;  // the enum parsers and presets of the texton module

namespace {

bool onOff(const std::string& v, const char* name) {
  if (v == "on") return true;
  if (v == "off") return false;
  throw std::invalid_argument(std::string("--") + name + " must be on or off");
}

std::vector<double> parseScales(const std::string& text) {
  std::vector<double> out;
  std::stringstream ss(text);
  for (std::string t; std::getline(ss, t, ',');) {
    const auto v = parseFiniteNumber(t);
    if (!v) throw std::invalid_argument("--scales: '" + t + "' is not a number");
    out.push_back(*v);
  }
  return out;
}

std::string joined(const std::vector<double>& v) {
  std::ostringstream o;
  for (std::size_t i = 0; i < v.size(); ++i) o << (i ? "," : "") << v[i];
  return o.str();
}

}  // namespace

void addPipelineOptions(CLI::App* cmd, PipelineOptions& o) {
  const TextonSettings d, g = TextonSettings::grayHistogram(), s = TextonSettings::seedRecipe();
  cmd->add_option("--preset", o.preset,
                  "default (best measured on real outdoor photos: Lab colour textons + gray seed15 "
                  "textons, histograms "
                  "and VLAD, chi2-kernel-map SVM), gray (issue 7's default: seed15, "
                  "contrast+Weber, 100 shared "
                  "textons, hard, intersection, 1-NN) or seed (the thesis: seed15, no "
                  "normalisation, downsample 4, "
                  "100 shared textons, soft bins, intersection, 1-NN)")
      ->check(CLI::IsMember(enumNames<TextonPreset>()))
      ->capture_default_str();
  cmd->add_option(
         "--bank", o.bank,
         "filter bank on the gray image: " + enumNameList<texton::BankType>() + " [preset: seed15]")
      ->check(CLI::IsMember(enumNames<texton::BankType>()));
  cmd->add_option("--bins", o.bins,
                  "hard or soft (eq. 5.2 over --soft-neighbours) [default/gray: hard, seed: soft]")
      ->check(CLI::IsMember(enumNames<texton::BinMode>()));
  cmd->add_option("--classifier", o.classifier,
                  "nn (1-NN, the seed's), ncm (nearest class mean) or svm (linear SVMs on the "
                  "--svm-kernel map) "
                  "[default: svm, gray/seed: nn]")
      ->check(CLI::IsMember(enumNames<texton::ClassifierType>()));
  cmd->add_option("--distance", o.distance,
                  "nn/ncm distance: " + enumNameList<texton::DistanceType>() +
                      " [default: " + std::string(toString(d.distance)) +
                      ", gray/seed: " + toString(g.distance) + "]")
      ->check(CLI::IsMember(enumNames<texton::DistanceType>()));
  cmd->add_option("--svm-kernel", o.svm_kernel,
                  "kernel the SVM's feature map approximates: " +
                      enumNameList<texton::KernelType>() + " [chi2]")
      ->check(CLI::IsMember(enumNames<texton::KernelType>()));
  cmd->add_option(
      "--svm-c", o.svm_c,
      "SVM cost of margin violations, > 0 [" + std::to_string(static_cast<int>(d.svm_c)) + "]");
  cmd->add_option("--vlad", o.vlad,
                  "add the textons' VLAD residual block (needs --classifier svm): on/off [default: "
                  "on, gray/seed: off]")
      ->check(CLI::IsMember({"on", "off"}));
  cmd->add_option("--colour", o.colour,
                  "colour space of the colour textons: gray (no colour features), opponent, lab "
                  "[default: lab, gray/seed: gray]")
      ->check(CLI::IsMember(enumNames<texton::ColourSpace>()));
  cmd->add_option(
      "--colour-textons", o.colour_textons,
      "colour textons; 0 = no colour histogram [" + std::to_string(d.colour_textons) + "]");
  cmd->add_option(
      "--colour-weight", o.colour_weight,
      "sum of the colour histogram in the feature; the texture histograms sum to 1 [0.5]");
  cmd->add_option("--colour-sigma", o.colour_sigma,
                  "Gaussian blur of the colour planes before quantisation [px] [2]");
  cmd->add_option("--scales", o.scales,
                  "texture scales: comma-separated factors >= 1, each filters the photo shrunk by "
                  "it with its own textons [" +
                      joined(d.scales) + "]");
  cmd->add_option("--fusion", o.fusion,
                  "multi-view fusion: " + enumNameList<texton::Fusion>() + " [average]")
      ->check(CLI::IsMember(enumNames<texton::Fusion>()));
  cmd->add_option(
      "--downsample", o.downsample,
      "anti-aliased shrink factor >= 1 applied before filtering [default/gray: 1, seed: " +
          std::to_string(static_cast<int>(s.downsample)) + "]");
  cmd->add_option(
      "--samples", o.samples,
      "random pixels per training image for k-means [" + std::to_string(d.samples_per_image) + "]");
  cmd->add_option("--textons", o.textons,
                  "shared dictionary size per scale (used when --textons-per-class 0) [default: " +
                      std::to_string(d.textons) + ", gray/seed: " + std::to_string(g.textons) +
                      "]");
  cmd->add_option("--textons-per-class", o.textons_per_class,
                  "k-means per class, concatenated; 0 = one shared dictionary of --textons [0]");
  cmd->add_option("--iterations", o.iterations,
                  "k-means iteration cap [" + std::to_string(d.kmeans_iterations) + "]");
  cmd->add_option("--soft-neighbours", o.soft_neighbours,
                  "nearest textons sharing a pixel's soft vote [8]");
  cmd->add_option("--patch", o.patch,
                  "> 0: train on --patches random patch x patch crops per photo and classify a "
                  "photo by the vote of its "
                  "patch x patch tiles (stride patch/2) [px]; 0 = whole photos [0]");
  cmd->add_option(
      "--patches", o.patches,
      "training patches per photo with --patch [" + std::to_string(d.patches_per_image) + "]");
  cmd->add_option("--seed", o.seed,
                  "seed of pixel and patch sampling, k-means++ and the SVM's order [1]");
  cmd->add_option("--weber", o.weber,
                  "Weber contrast normalisation of responses: on/off [default/gray: on, seed: off]")
      ->check(CLI::IsMember({"on", "off"}));
  cmd->add_option(
         "--contrast", o.contrast,
         "zero-mean unit-variance image normalisation: on/off [default/gray: on, seed: off]")
      ->check(CLI::IsMember({"on", "off"}));
  cmd->add_option("--mr8-abs-edge", o.mr8_abs,
                  "MR8: |edge| before the max over orientations: on/off [on]")
      ->check(CLI::IsMember({"on", "off"}));
}

void addBoostOptions(CLI::App* cmd, BoostOptions& o) {
  const TextonBoostSettings d;
  const auto opt = [&](const char* name, int& field, const std::string& what, int def) {
    cmd->add_option(name, field, "TextonBoost: " + what + " [" + std::to_string(def) + "]");
  };
  opt("--tb-max-side", o.max_side, "photos shrunk so their longer side is at most this [px]",
      d.max_side);
  opt("--tb-textons", o.textons, "textons of the 17-D colour bank", d.textons);
  opt("--tb-rounds", o.rounds, "boosting rounds", d.rounds);
  opt("--tb-pool", o.pool, "random texture-layout features precomputed for training", d.pool);
  opt("--tb-candidates", o.candidates, "pool features tried per round", d.candidates);
  opt("--tb-box", o.box, "rectangle corners within +-this of the pixel [px]", d.box);
  opt("--tb-train-stride", o.train_stride, "grid spacing of the training pixels [px]",
      d.train_stride);
  opt("--tb-test-stride", o.test_stride, "grid spacing of the classified pixels [px]",
      d.test_stride);
  cmd->add_option("--tb-seed", o.seed,
                  "TextonBoost: seed of sampling, k-means++, feature pool and candidates [1]");
}

TextonBoostSettings resolveBoostParams(const BoostOptions& o) {
  TextonBoostSettings p;
  for (auto [value, field] : {std::pair<int, int*>{o.max_side, &p.max_side},
                              {o.textons, &p.textons},
                              {o.rounds, &p.rounds},
                              {o.pool, &p.pool},
                              {o.candidates, &p.candidates},
                              {o.box, &p.box},
                              {o.train_stride, &p.train_stride},
                              {o.test_stride, &p.test_stride}})
    if (value >= 0) *field = value;
  if (o.seed >= 0) p.seed = static_cast<std::uint32_t>(o.seed);
  p.validate();
  return p;
}

void addInputOptions(CLI::App* cmd, InputOptions& in) {
  cmd->add_option(
         "--max-side", in.max_side,
         "shrink each photo (anti-aliased) so its longer side is at most this [px]; 0 = off")
      ->capture_default_str();
  cmd->add_option("--tile", in.tile,
                  "cut each filtered image into tiles of this size, each its own sample [px after "
                  "--downsample]; 0 = whole image")
      ->capture_default_str();
  cmd->add_flag("--views", in.views,
                "files named <sample>_<view>.<ext> in one class folder are views of one sample");
  cmd->add_flag("--pair-tiles", in.pair_tiles,
                "consecutive tiles of one image form one two-view sample (pseudo-views)");
}

TextonSettings resolveParams(const PipelineOptions& o) {
  TextonSettings p = TextonSettings::preset(fromStringOrThrow<TextonPreset>(o.preset));
  if (!o.bank.empty()) p.bank = fromStringOrThrow<BankType>(o.bank);
  if (!o.bins.empty()) p.bins = fromStringOrThrow<BinMode>(o.bins);
  if (!o.classifier.empty()) p.classifier = fromStringOrThrow<ClassifierType>(o.classifier);
  if (!o.distance.empty()) p.distance = fromStringOrThrow<DistanceType>(o.distance);
  if (!o.svm_kernel.empty()) p.svm_kernel = fromStringOrThrow<KernelType>(o.svm_kernel);
  if (o.svm_c >= 0) p.svm_c = o.svm_c;
  if (!o.vlad.empty()) p.vlad = onOff(o.vlad, "vlad");
  // Choosing nn or ncm explicitly on a preset with VLAD drops VLAD unless --vlad on was asked
  // for (validate() then names the conflict): a distance classifier has no use for residuals.
  if (!o.classifier.empty() && p.classifier != ClassifierType::Svm && o.vlad.empty())
    p.vlad = false;
  if (!o.colour.empty()) p.colour = fromStringOrThrow<ColourSpace>(o.colour);
  if (o.colour_textons >= 0) p.colour_textons = o.colour_textons;
  // A colour space on a gray preset needs colour textons to mean anything.
  if (p.colour != ColourSpace::Gray && p.colour_textons == 0 && o.colour_textons < 0)
    p.colour_textons = TextonSettings().colour_textons;
  if (o.colour_weight >= 0) p.colour_weight = o.colour_weight;
  if (o.colour_sigma >= 0) p.colour_sigma = o.colour_sigma;
  if (!o.scales.empty()) p.scales = parseScales(o.scales);
  if (!o.fusion.empty()) p.fusion = fromStringOrThrow<Fusion>(o.fusion);
  if (o.downsample >= 0) p.downsample = o.downsample;
  if (o.samples >= 0) p.samples_per_image = o.samples;
  if (o.textons >= 0) p.textons = o.textons;
  if (o.textons_per_class >= 0) p.textons_per_class = o.textons_per_class;
  if (o.iterations >= 0) p.kmeans_iterations = o.iterations;
  if (o.soft_neighbours >= 0) p.soft_neighbours = o.soft_neighbours;
  if (o.patch >= 0) p.patch = o.patch;
  if (o.patches >= 0) p.patches_per_image = o.patches;
  if (o.seed >= 0) p.seed = static_cast<std::uint32_t>(o.seed);
  if (!o.weber.empty()) p.weber = onOff(o.weber, "weber");
  if (!o.contrast.empty()) p.normalise_contrast = onOff(o.contrast, "contrast");
  if (!o.mr8_abs.empty()) p.mr8_abs_edge = onOff(o.mr8_abs, "mr8-abs-edge");
  p.validate();
  return p;
}

nlohmann::json toJson(const InputOptions& in) {
  return {{"max_side", in.max_side},
          {"tile", in.tile},
          {"views", in.views},
          {"pair_tiles", in.pair_tiles}};
}

InputOptions inputFromJson(const nlohmann::json& j) {
  InputOptions in;
  in.max_side = j.value("max_side", 0);
  in.tile = j.value("tile", 0);
  in.views = j.value("views", false);
  in.pair_tiles = j.value("pair_tiles", false);
  return in;
}

void applyMaxSide(const InputOptions& in, ColourImage& img) {
  const int longest = std::max(img.width(), img.height());
  if (in.max_side <= 0 || longest <= in.max_side) return;
  for (GrayImage& plane : img.rgb)
    plane = downsample(plane, static_cast<double>(longest) / in.max_side);
}

nlohmann::json textonResultFields(const TextonResult& r, const TextonSettings& params) {
  const auto finiteOrNull = [](double v) {
    return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
  };
  return {{"status", "ok"},
          {"label", r.label},
          {"best_distance", finiteOrNull(r.best_distance)},
          {"second_label", r.second_label},
          {"second_distance", finiteOrNull(r.second_distance)},
          {"distance", params.classifier == ClassifierType::Svm ? std::string("svm")
                                                                : toString(params.distance)}};
}

TextonKeywordOptions textonOptionsFromKeywords(
    const std::vector<std::pair<std::string, std::string>>& keywords) {
  CLI::App app;
  PipelineOptions pipeline;
  TextonKeywordOptions out;
  addPipelineOptions(&app, pipeline);
  addInputOptions(&app, out.input);
  parseKeywords(app, keywords);
  for (const char* name : {"--tile", "--views", "--pair-tiles"})
    if (app.count(name) > 0)
      throw std::invalid_argument(std::string(name + 2) +
                                  ": not an option here; pass tiles or views as arrays");
  out.params = resolveParams(pipeline);
  return out;
}

}  // namespace pcl_terrain::options
