#pragma once
// The three sub-commands. Each reports failed inputs through the shell and returns the process
// exit code: 0 all good, 1 some inputs failed. Their records' schemas are defined here.
#include "sample_sets.h"

#include <filesystem>
#include <string>
#include <vector>

namespace pcl_terrain::texton::app {

/// The "schema" of each subcommand's JSON records (docs/TEXTON.md "Tool").
constexpr const char* kTrainSchema = "texton-train/1";
constexpr const char* kClassifySchema = "texton-classify/1";
constexpr const char* kEvalSchema = "texton-eval/1";

struct TrainArgs {
  std::string dir, model, method = "texton";
  PipelineOptions pipeline;
  BoostOptions boost;
  InputOptions input;
};
int runTrain(ToolShell& shell, const TrainArgs& a);

struct ClassifyArgs {
  std::string model, method, distance, texton_maps, label_maps;  // method: "" = the model file's
  std::vector<std::string> inputs;
};
int runClassify(ToolShell& shell, const ClassifyArgs& a);

struct EvalArgs {
  std::string dir, model, split = "random", csv, markdown, method = "texton",
                          banks = "seed15,lm,schmid,mr8";
  int repeats = 5, train_per_class = 0;
  long long split_seed = 1;
  std::vector<std::string> groups;  // NAME=CLASS,CLASS,...
  bool sweep = false, lbp = false;
  PipelineOptions pipeline;
  BoostOptions boost;
  InputOptions input;
};
int runEval(ToolShell& shell, const EvalArgs& a);

/// The TextonBoost sides of train, classify and eval -m (cmd_textonboost.cpp).
int runTrainBoost(ToolShell& shell, const TrainArgs& a);
int runClassifyBoost(ToolShell& shell, const ClassifyArgs& a);
int evalBoostModel(ToolShell& shell, const EvalArgs& a);

/// Writes a texton or class map PNG atomically; false (reported as a failure of out) when it fails.
bool writeMapPng(ToolShell& shell, const std::filesystem::path& out, const std::vector<int>& map,
                 int w, int h);

/// Milliseconds since an arbitrary epoch, for PCL-style "[done, 3.2 ms : ...]" lines.
double nowMs();

}  // namespace pcl_terrain::texton::app
