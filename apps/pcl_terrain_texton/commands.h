#pragma once
// The three sub-commands. Each returns the process exit code: 0 all good, 1 some inputs failed.
#include "pipeline_options.h"

#include <string>
#include <vector>

namespace pcl_terrain::texton::app {

struct TrainArgs {
  std::string dir, model, method = "texton";
  PipelineOptions pipeline;
  BoostOptions boost;
  InputOptions input;
};
int runTrain(const TrainArgs& a);

struct ClassifyArgs {
  std::string model, method, distance, texton_maps, label_maps;  // method: "" = the model file's
  bool json = false;
  std::vector<std::string> inputs;
};
int runClassify(const ClassifyArgs& a);

struct EvalArgs {
  std::string dir, model, split = "random", csv, markdown, method = "texton", banks = "seed15,lm,schmid,mr8";
  int repeats = 5, train_per_class = 0;
  long long split_seed = 1;
  std::vector<std::string> groups;  // NAME=CLASS,CLASS,...
  bool json = false, sweep = false, lbp = false;
  PipelineOptions pipeline;
  BoostOptions boost;
  InputOptions input;
};
int runEval(const EvalArgs& a);

/// The TextonBoost sides of train, classify and eval -m (cmd_textonboost.cpp).
int runTrainBoost(const TrainArgs& a);
int runClassifyBoost(const ClassifyArgs& a);
int evalBoostModel(const EvalArgs& a);

/// Milliseconds since an arbitrary epoch, for PCL-style "[done, 3.2 ms : ...]" lines.
double nowMs();

}  // namespace pcl_terrain::texton::app
