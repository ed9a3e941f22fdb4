#pragma once
// The one way the tests run a command-line tool: as a user would, with stdout and stderr captured
// apart, a timeout, and the JSON lines parsed.
#include "support/temp_dir_test.h"
#include "support/test_files.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace pcl_terrain::test {

/// What one run of a tool did.
struct ToolRun {
  int exit_code = -1;    ///< process exit code; 128 + signal if it died of one, 124 on timeout
  std::string out;       ///< stdout
  std::string err;       ///< stderr
  long peak_rss_kb = 0;  ///< largest resident set of the tool (or any process it waited for) [KiB]
  double seconds = 0;    ///< wall time [s]
  /// Non-empty lines of stdout.
  std::vector<std::string> outLines() const;
  /// Every stdout line parsed as JSON (throws nlohmann::json::parse_error on a line that is not).
  std::vector<nlohmann::json> jsonLines() const;
};

/// How to run it.
struct RunOptions {
  std::vector<std::string> unset_env;    ///< environment variables removed first (e.g. DISPLAY)
  std::vector<std::string> set_env;      ///< NAME=VALUE settings added (e.g. DISPLAY=:7777)
  int timeout_s = 60;                    ///< killed after this [s]
  std::string stdin_file = "/dev/null";  ///< what the tool reads on stdin
};

/// Runs "tool args..." (each argument shell-quoted, so paths may hold spaces).
ToolRun runTool(const std::string& tool, const std::vector<std::string>& args,
                const RunOptions& options = {});

/// Splits a space-separated argument string ("a.pcd --json -o out") into arguments.
std::vector<std::string> words(const std::string& text);

/// A tool's fixed arguments followed by one call's own.
std::vector<std::string> concat(std::vector<std::string> first,
                                const std::vector<std::string>& then);

/// The path of a tool binary from the build (the macros set in tests/tools/CMakeLists.txt).
std::string toolPath(const std::string& name);

}  // namespace pcl_terrain::test
