#pragma once
// Runs a command-line tool and captures what it prints.
#include <string>
#include <vector>

namespace pcl_terrain::test {

struct ToolRun {
  int exit_code = -1;
  std::string out;  // stdout
  std::string err;  // stderr
  std::vector<std::string> outLines() const;
};

/// Runs "tool args..." (arguments are shell-quoted) with a timeout of 60 s.
ToolRun runTool(const std::string& tool, const std::vector<std::string>& args);

/// A fresh empty directory under the system temp dir, removed by the caller if wanted.
std::string makeTempDir(const std::string& tag);

}  // namespace pcl_terrain::test
