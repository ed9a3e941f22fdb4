#pragma once
// eval --sweep: the 1-NN table of issue 7 (every bank x hard/soft x distance, x fusion with
// views, ablations towards the seed's recipe), each rate the mean over the protocol's splits.
#include "commands.h"
#include "sample_sets.h"

namespace pcl_terrain::texton::app {

/// Prints the Markdown table (timings on stderr unless -q); returns the exit code (0).
int runSweep(const ToolShell& shell, const EvalArgs& a, const Protocol& protocol);

}  // namespace pcl_terrain::texton::app
