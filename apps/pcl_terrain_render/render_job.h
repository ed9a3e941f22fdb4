#pragma once
// One input file through the tool: load, classify, draw the requested views, write the files.
#include "render_cli.h"

#include <pcl_terrain/common/status.h>

#include <string>
#include <utility>
#include <vector>

namespace pcl_terrain::apps {

/// What happened to one input.
struct JobReport {
  Status status = Status::Error;  // ok: every requested file was written
  std::string error;              // why not, one line, without the file name
  std::string summary;            // class and passability, for the stdout line
  std::string terrain_class;      // class name when the classification is ok
  bool passable = false;
  std::vector<std::string> written;                      // paths of the files written
  std::size_t points = 0;                                // finite points classified [count]
  double classify_ms = 0.0, render_ms = 0.0;             // [ms]
  std::vector<std::pair<std::string, double>> stage_ms;  // per view/export [ms], for --verbose
};

/// \brief Processes one input file through the picture plugin. stem names the outputs
///        (OUT_DIR/<stem>_<view>.png ...); volume_allowed is false when no X display answers (then
///        --volume is skipped, not attempted). A plugin that cannot be loaded fails the input.
JobReport renderOne(const std::string& path, const std::string& stem, const RenderRequest& request,
                    bool volume_allowed);

/// \brief True if an X server answers for --volume's OpenGL view; else \a message says why (no
///        display, or the picture plugin could not be loaded).
bool volumeDisplayAvailable(std::string& message);

}  // namespace pcl_terrain::apps
