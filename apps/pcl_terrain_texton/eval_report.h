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

}  // namespace pcl_terrain::texton::app
