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

/// Fails early (before any work) when --csv or --markdown cannot be written: prints the reason
/// naming the file and returns false.
bool outputsWritable(const EvalArgs& a);

/// Prints the report of the outcomes (one per split, named in names) and writes --csv /
/// --markdown atomically. warning (if any) is printed in the report and put in the JSON.
/// \return 0, or 1 when a file could not be written or a split failed to train.
int report(const EvalArgs& a, const std::string& title, const std::vector<std::string>& names,
           const std::vector<SplitOutcome>& outcomes, const std::string& warning);

}  // namespace pcl_terrain::texton::app
