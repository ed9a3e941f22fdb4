#pragma once
// The evaluation's output: per-split rates, their mean and spread, pooled per-class and group
// rates and the pooled confusion matrix, as text or one JSON line; --csv / --markdown files.
#include "commands.h"
#include "eval_methods.h"

#include <map>
#include <string>
#include <vector>

namespace pcl_terrain::texton::app {

/// "--group NAME=CLASS,CLASS" options to class -> group. Throws std::invalid_argument for a
/// malformed entry or a class named in two groups.
std::map<std::string, std::string> parseGroups(const std::vector<std::string>& groups);

/// Fails early (before any work) when --csv or --markdown cannot be written: reports the file as a
/// failure with the reason and returns false.
bool outputsWritable(ToolShell& shell, const EvalArgs& a);

/// Prints the report of the outcomes (one per split, named in names; one texton-eval/1 record with
/// --json) and writes --csv / --markdown atomically. warning (if any) is printed in the report and
/// put in the JSON. A file that cannot be written is a failure; a split that failed to train marks
/// the run failed (exit 1).
void report(ToolShell& shell, const EvalArgs& a, const std::string& title,
            const std::vector<std::string>& names, const std::vector<SplitOutcome>& outcomes,
            const std::string& warning);

/// Scores a saved model on every photo of --dir as one test split and reports it. prepare(sets)
/// gives what the model classifies (texton maps for a TextonClassifier, the photos themselves for
/// TextonBoost) and is timed with classify(prepared set), which gives a set's label; what names
/// the model in the report's title. No set at all is a failure of --dir.
template <typename Set, typename Prepare, typename Classify>
int reportWholeDirectory(ToolShell& shell, const EvalArgs& a, const std::string& what,
                         const std::vector<Set>& sets, Prepare prepare, Classify classify) {
  if (sets.empty()) {
    shell.reportFailure(a.dir, "no readable image");
    return 1;
  }
  SplitOutcome o;
  o.status = Status::Ok;
  const double t0 = nowMs();
  for (const auto& s : prepare(sets)) {
    o.cm.add(s.label, classify(s));
    ++o.test_samples;
  }
  o.test_ms = nowMs() - t0;
  report(shell, a, what + " " + a.model + " on " + a.dir, {"all images"}, {o}, "");
  return shell.exitCode();
}

}  // namespace pcl_terrain::texton::app
