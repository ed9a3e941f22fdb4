#pragma once
// Command line of pcl_terrain_render: what to draw, where, and the classifier's settings under the
// same option names as pcl_terrain_classify.
#include <pcl_terrain/apps/tool_shell.h>
#include <pcl_terrain/hough/decision_thresholds.h>

#include <optional>
#include <string>
#include <vector>

namespace pcl_terrain::apps {

/// What one run of the tool does.
struct RenderRequest {
  std::vector<std::string> inputs;  // files and directories as typed
  std::string out_dir;              // where the PNG/VTI/CSV files go
  bool histogram = false, volume = false, sorted = false, cloud = false;  // the four views
  bool export_vti = false, export_csv = false;
  bool classify = false;               // overlay the decision in a corner of every view
  bool verbose = false;                // time of every view on stdout
  int width = 1024, height = 640;      // [px]
  HoughClassifierSettings parameters;  // preset + overrides, validated
  CloudFrame input_frame = CloudFrame::Sensor;
};

/// Registers the tool's options on shell and parses argv into request: nullopt to go on, else the
/// exit code (help and --version: 0, usage error: 2, with one line naming the problem on stderr).
std::optional<int> parseCommandLine(ToolShell& shell, int argc, char** argv,
                                    RenderRequest& request);

}  // namespace pcl_terrain::apps
