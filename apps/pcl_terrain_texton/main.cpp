// pcl_terrain_texton: train, classify and evaluate texton terrain classifiers (seed 002, ch. 5-6).
// Thin: parse the command line (the shared ToolShell, one subcommand), call pcl_terrain::texton,
// print. Exit 0 all good, 1 some inputs failed (each named with its reason, the rest still
// processed), 2 usage error.
#include "commands.h"
#include "sample_sets.h"

#include <pcl_terrain/texton/model_io.h>

#include <CLI/CLI.hpp>
#include <pcl/console/print.h>

#include <stdexcept>

using namespace pcl_terrain::texton;
using namespace pcl_terrain::texton::app;

namespace {
constexpr const char* kTool = "pcl_terrain_texton";
// The opening of --help: what the tool does and in which frames.
constexpr const char* kDescription = R"(
Texton terrain classifier: learn textons from labelled photos, classify images, evaluate.)";
// What one --json record holds.
constexpr const char* kJsonHelp =
    "one record per result: texton-train/1, texton-classify/1 or texton-eval/1 (see each "
    "subcommand's --help; docs/TEXTON.md)";

int runTexton(int argc, char** argv) {
  ToolShell shell(kTool, kDescription, kClassifySchema, kJsonHelp);
  CLI::App& app = shell.app();
  app.require_subcommand(1);
  bool verbose = false;
  app.add_flag("-v,--verbose", verbose, "print PCL warnings and debug output");

  TrainArgs ta;
  auto* train = shell.addSubcommand(
      "train", "learn a model from DIR, whose sub-folders are the class names", kTrainSchema,
      "one texton-train/1 record: model, method, files, samples, textons, dims or "
      "learners, classifier, ms");
  train->add_option("DIR", ta.dir, "training directory: DIR/<class>/*.png|jpg")
      ->required()
      ->check(CLI::ExistingDirectory);
  train->add_option("-o,--output", ta.model, "model file to write (JSON)")->required();
  train
      ->add_option(
          "--method", ta.method,
          "texton (this pipeline) or textonboost (Shotton et al.'s baseline; --tb-* options)")
      ->check(CLI::IsMember({"texton", "textonboost"}))
      ->capture_default_str();
  addPipelineOptions(train, ta.pipeline);
  addBoostOptions(train, ta.boost);
  addInputOptions(train, ta.input);

  ClassifyArgs ca;
  auto* classify = shell.addSubcommand(
      "classify", "label images with a trained model", kClassifySchema,
      "one texton-classify/1 record per image: file (or sample and views when the "
      "model was trained with --views), label, best_distance, second_label, "
      "second_distance, distance, ms");
  classify->add_option("-m,--model", ca.model, "model file from train")->required();
  classify->add_option("INPUTS", ca.inputs, "image files or directories (searched recursively)")
      ->required();
  classify
      ->add_option("--distance", ca.distance,
                   "override the model's distance: " + pcl_terrain::enumNameList<DistanceType>())
      ->check(CLI::IsMember(pcl_terrain::enumNames<DistanceType>()));
  classify
      ->add_option("--texton-map", ca.texton_maps,
                   "write each input's texton map as <DIR>/<stem>.textons.png")
      ->check(CLI::ExistingDirectory);
  classify
      ->add_option("--method", ca.method,
                   "texton or textonboost: must match the model file (default: the file's)")
      ->check(CLI::IsMember({"texton", "textonboost"}));
  classify
      ->add_option("--label-map", ca.label_maps,
                   "TextonBoost models: write each input's per-pixel class map as "
                   "<DIR>/<stem>.labels.png (colour = "
                   "class index in sorted class order)")
      ->check(CLI::ExistingDirectory);

  EvalArgs ea;
  auto* eval = shell.addSubcommand(
      "eval", "recognition rate, per-class rates and confusion matrix on DIR/<class>/...",
      kEvalSchema,
      "one texton-eval/1 summary record: what, method, rate, rate_sd, splits, "
      "classifications, split_rates, class_rates, group_rate, warning (not with --sweep)");
  eval->add_option("DIR", ea.dir, "labelled directory: DIR/<class>/*.png|jpg")
      ->required()
      ->check(CLI::ExistingDirectory);
  auto* model_opt = eval->add_option("-m,--model", ea.model,
                                     "evaluate this model on every image of DIR (no split)");
  auto* split_opt =
      eval->add_option(
              "--split", ea.split,
              "train and test on DIR: random (photo-disjoint, class-balanced, --repeats splits), "
              "alternate (photo-disjoint: even-numbered samples of each class train, odd test) or "
              "half (the seed's: right halves train, left halves test -- the SAME photos on both "
              "sides, so the rate is inflated; printed with a warning)")
          ->check(CLI::IsMember({"random", "alternate", "half"}))
          ->capture_default_str();
  model_opt->excludes(split_opt);
  eval->add_option("--repeats", ea.repeats,
                   "random splits to average (split seeds --split-seed, +1, ...)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  eval->add_option("--split-seed", ea.split_seed, "seed of the first random split")
      ->capture_default_str();
  eval->add_option("--train-per-class", ea.train_per_class,
                   "training samples per class in a random split; 0 = half of each class (each "
                   "class keeps a test sample)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  eval->add_option("--method", ea.method,
                   "texton (this pipeline), textonboost (Shotton et al.'s baseline: 17-D colour "
                   "textons, texture-layout "
                   "features, JointBoost per pixel, photos by their pixels' vote; --tb-* options) "
                   "or lbp (the uniform "
                   "LBP baseline, radii 1-3, chi2 1-NN)")
      ->check(CLI::IsMember({"texton", "textonboost", "lbp"}))
      ->capture_default_str();
  eval->add_option("--group", ea.groups,
                   "NAME=CLASS,CLASS,...: also report the rate of groups of classes (a prediction "
                   "in the true class's "
                   "group counts as right); repeat for each group");
  eval->add_flag("--sweep", ea.sweep,
                 "1-NN table of every bank x hard/soft x distance (x fusion with views) and "
                 "ablations towards the seed's "
                 "recipe, each rate the mean over the splits");
  eval->add_option("--banks", ea.banks, "banks for --sweep, comma-separated")
      ->capture_default_str();
  eval->add_flag("--lbp", ea.lbp,
                 "with --sweep: add the uniform LBP baseline (radii 1-3, chi-squared)");
  eval->add_option("--csv", ea.csv, "write the (pooled) confusion matrix as CSV to this file");
  eval->add_option("--markdown", ea.markdown,
                   "write the (pooled) confusion matrix as Markdown to this file");
  addPipelineOptions(eval, ea.pipeline);
  addBoostOptions(eval, ea.boost);
  addInputOptions(eval, ea.input);

  if (const std::optional<int> exit_code = shell.parse(argc, argv)) return *exit_code;
  if (!verbose) pcl::console::setVerbosityLevel(pcl::console::L_ERROR);
  const std::string& model = train->parsed() ? ta.model : classify->parsed() ? ca.model : ea.model;
  try {
    if (train->parsed()) return runTrain(shell, ta);
    if (classify->parsed()) return runClassify(shell, ca);
    return runEval(shell, ea);
  } catch (const std::invalid_argument& e) {
    return shell.usageError(e.what());
  } catch (const ModelError& e) {  // the model could not be read or written: that input failed
    reportError(shell, model, e);
    return shell.exitCode();
  }
}
}  // namespace

int main(int argc, char** argv) {
  return pcl_terrain::apps::runGuarded(kTool, [&] { return runTexton(argc, argv); });
}
