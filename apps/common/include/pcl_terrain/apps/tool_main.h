#pragma once
// The steps every tool's main() takes the same way: parse the command line, report a usage error,
// and report the arguments that named no input before the batch starts.
#include <pcl_terrain/common/input_files.h>

#include <CLI/CLI.hpp>

#include <optional>
#include <string>

namespace pcl_terrain::apps {

/// Parses argv into `app`; nullopt to go on, else the exit code to return at once (0 after
/// printing --help, 2 after printing a usage error).
std::optional<int> parseCommandLine(CLI::App& app, int argc, char** argv);

/// Prints "tool: message" and the hint to run --help on stderr; returns 2, every tool's exit code
/// for a usage error.
int usageError(const std::string& tool, const std::string& message);

/// Prints each argument of `list.errors`: with `json` a JSON Lines object {file, status "error",
/// error} on stdout, else "tool: ARG: reason" on stderr. Returns true if there was any.
bool reportInputErrors(const io::InputList& list, bool json, const std::string& tool);

}  // namespace pcl_terrain::apps
