#pragma once
// The hostile-input corpus of issue 15: small malformed files (and absurd arguments) written by
// code, one case per way an input can be wrong, each with the exit code and the reason a tool must
// give. Why generated and not stored: each file is a few bytes, and the generator says how it was
// made.
#include <string>
#include <utility>
#include <vector>

namespace pcl_terrain::test {

/// One malformed input run through one tool.
struct HostileCase {
  /// The fields every case gives, in this order (the later ones default, without -Wextra's
  /// missing-initializer warning of a brace list).
  HostileCase(std::string name_, std::string tool_, std::vector<std::string> args_, int exit_code_,
              std::string reason_, bool good_input_too_, bool json_lines_)
      : name(std::move(name_)),
        tool(std::move(tool_)),
        args(std::move(args_)),
        exit_code(exit_code_),
        reason(std::move(reason_)),
        good_input_too(good_input_too_),
        json_lines(json_lines_) {}
  std::string name;               ///< unique, a valid test name
  std::string tool;               ///< binary name ("pcl_terrain_classify")
  std::vector<std::string> args;  ///< the whole command line after the tool
  int exit_code = 1;              ///< what the tool must return
  std::string reason;             ///< a substring of stdout + stderr that states the reason
  bool good_input_too = false;  ///< a good cloud follows the bad one: its record must say "ok"-like
  bool json_lines = true;       ///< stdout must be valid JSON Lines (--json given)
  /// A well-formed input that readers used to get wrong (issue 30): the tool is given it and then
  /// reference.pcd (the same points as PCD); both records must be equal but for "file" and timings.
  bool same_as_reference = false;
  /// For a well-formed input (exit_code 0): the status its record must have ("insufficient_data");
  /// empty: anything but "error".
  std::string first_status;
};

/// The corpus's cases with their inputs under dir; with write, the files are written too (dir must
/// exist and hold good.pcd, the SR-3000 frame the PLY variants and reference.pcd are made of).
/// Without, only the cases (cheap: for registering the tests).
std::vector<HostileCase> hostileCorpus(const std::string& dir, bool write);

}  // namespace pcl_terrain::test
