#pragma once
// The methods eval compares on the same splits: the texton classifier, the LBP baseline and
// TextonBoost. Each filters every sample once, then trains and tests per split.
#include "commands.h"
#include "sample_sets.h"

#include <pcl_terrain/common/status.h>
#include <pcl_terrain/texton/confusion_matrix.h>

#include <memory>

namespace pcl_terrain::texton::app {

/// What one split gave.
struct SplitOutcome {
  ConfusionMatrix cm;
  double train_ms = 0.0, test_ms = 0.0;
  std::size_t train_samples = 0, test_samples = 0;
  Status status = Status::Error;  // error: training failed
};

/// A method with its per-sample preprocessing done, ready to run splits of one protocol.
class MethodRunner {
 public:
  virtual ~MethodRunner() = default;
  virtual SplitOutcome run(const Split& split) = 0;
  /// One line describing the method and its settings, for the report.
  virtual std::string describe() const = 0;
};

/// The runner for a.method ("texton", "lbp", "textonboost"); prepares every sample of the protocol.
/// Throws std::invalid_argument for impossible settings.
std::unique_ptr<MethodRunner> makeRunner(const EvalArgs& a, const Protocol& protocol);

}  // namespace pcl_terrain::texton::app
