#pragma once
// Command line of pcl_terrain_render: what to draw, where, and the classifier's settings under the
// same option names as pcl_terrain_classify.
#include <pcl_terrain/hough/decision_thresholds.h>

#include <string>
#include <vector>

namespace pcl_terrain::render_app {

/// What one run of the tool does.
struct RenderRequest {
  std::vector<std::string> inputs;   // files and directories as typed
  std::string out_dir;               // where the PNG/VTI/CSV files go
  bool histogram = false, volume = false, sorted = false, cloud = false;  // the four views
  bool export_vti = false, export_csv = false;
  bool classify = false;             // overlay the decision in a corner of every view
  bool quiet = false;                // no per-file line on stdout
  bool verbose = false;              // time of every view on stdout
  bool json = false;                 // JSON Lines on stdout, one object per input
  int width = 1024, height = 640;    // [px]
  HoughClassifierParameters parameters;  // preset + overrides, validated
};

/// Outcome of parsing: run, exit now with code (help: 0, usage error: 2).
struct ParseResult {
  bool run = false;
  int exit_code = 0;
};

/// Parses argv; on a usage error prints one line naming the problem to stderr.
ParseResult parseCommandLine(int argc, char** argv, RenderRequest& request);

}  // namespace pcl_terrain::render_app
