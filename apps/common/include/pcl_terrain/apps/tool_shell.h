#pragma once
/// \file tool_shell.h
/// \brief The conventions all seven pcl_terrain tools share, in one place (docs/ARCHITECTURE.md
/// "Tools").
///
/// - `-h/--help` lists every option with its default; `--version` prints the project version.
/// - `--json`: one JSON object per input on stdout (JSON Lines), each with "schema" first
///   ("classify/1", ...); without it, readable lines on stdout and failures on stderr.
/// - A failed input is `{"schema", "file", "status": "error", "error"}` (or "tool: FILE: reason" on
///   stderr); the batch goes on with the rest.
/// - `-q/--quiet`: no progress bar and no summary lines; results and failures still print.
/// - A progress bar on stderr for long jobs when stderr is a terminal.
/// - Exit 0 all good, 1 some inputs failed, 2 usage error.

#include <pcl_terrain/options/cli_fwd.h>
#include <pcl_terrain/apps/progress_bar.h>
#include <pcl_terrain/common/input_files.h>

#include <nlohmann/json.hpp>

#include <atomic>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace pcl_terrain::apps {

/// \brief One tool's command line and output conventions.
class ToolShell {
 public:
  /// \brief name: the binary ("pcl_terrain_classify"); description: the opening of --help (what
  /// the tool does, its frames; a leading line break is dropped); schema: its records' "schema"
  /// ("classify/1"); json_help: what one --json record holds. Adds --version, --json and
  /// -q/--quiet, which every tool has.
  ToolShell(std::string name, const std::string& description, std::string schema,
            const std::string& json_help);
  ~ToolShell();

  /// \brief The CLI11 app, to add the tool's own options.
  CLI::App& app() { return *app_; }
  /// \brief The binary's name.
  const std::string& name() const { return name_; }
  /// \brief The records' schema.
  const std::string& schema() const { return schema_; }

  /// \brief Adds the required positional clouds (files of any format loadCloud() reads, or
  /// directories); what names them in the help ("files", "frames").
  void addCloudInputs(std::vector<std::string>& inputs, const std::string& what = "files");
  /// \brief For batches of independent clouds: addCloudInputs() plus --threads N and --shard k/N.
  void addBatchInputs(std::vector<std::string>& inputs);
  /// \brief A subcommand with its own records' schema (parse() picks it) and the shell's --json and
  /// -q.
  CLI::App* addSubcommand(const std::string& name, const std::string& description,
                          std::string schema, const std::string& json_help);

  /// \brief Parses argv: nullopt to go on, else the exit code to return at once (0 after --help or
  /// --version, 2 after printing a usage error).
  std::optional<int> parse(int argc, char** argv);

  /// \brief --json was given.
  bool json() const { return json_; }
  /// \brief -q was given.
  bool quiet() const { return quiet_; }
  /// \brief --threads (>= 1).
  unsigned threads() const { return threads_ == 0 ? 1u : threads_; }
  /// \brief The --shard of this run's inputs (0/1 if not given).
  const io::ShardSpec& shard() const { return shard_spec_; }

  /// \brief Prints "tool: message" and the --help hint on stderr; returns 2.
  int usageError(const std::string& message) const;
  /// \brief Prints "tool: message" on stderr (configuration errors, notes).
  void note(const std::string& message) const;
  /// \brief {"schema": schema()}, to fill with the record's keys.
  nlohmann::json record() const;
  /// \brief Prints one record as a JSON line on stdout (bytes that are not UTF-8 replaced, never
  /// throws).
  void emit(const nlohmann::json& record) const;
  /// \brief Reports a failed input (JSON failure record with --json, "tool: FILE: reason" on stderr
  /// otherwise) and marks the run as failed.
  void reportFailure(const std::string& file, const std::string& error);
  /// \brief Reports each argument that named no input (true if there was one) and, unless -q,
  /// notes the inputs left out on purpose (links to a file already listed) on stderr.
  bool reportInputErrors(const io::InputList& list);
  /// \brief Marks the run as failed without printing (the caller printed).
  void markFailed() { failed_ = true; }
  /// \brief A progress bar over total items, off with -q or when stderr is not a terminal.
  std::unique_ptr<ProgressBar> progress(std::size_t total) const;
  /// \brief 1 if any failure was reported or marked, else 0.
  int exitCode() const { return failed_ ? 1 : 0; }

 private:
  // By pointer, so that files using the shell need not parse CLI11 (tool_shell.cpp does).
  std::unique_ptr<CLI::App> app_;
  std::string name_, schema_;
  bool json_ = false, quiet_ = false;
  std::vector<std::pair<CLI::App*, std::string>> subcommands_;  // with their schemas
  unsigned threads_ = 1;
  std::string shard_text_;
  io::ShardSpec shard_spec_;
  std::atomic<bool> failed_{false};
};

/// \brief Names for per-input output files that never collide: the input's file name without its
/// cloud extension ("a/scan.pcd" -> "scan"), and "scan_2", "scan_3", ... for later inputs of the
/// same name (a/scan.pcd, a/scan.ply, b/scan.pcd). Assign in input order so every run names alike.
class OutputNames {
 public:
  /// \brief The next unique stem for path.
  std::string claim(const std::string& path);

 private:
  std::map<std::string, int> seen_;
};

/// \brief The file name of path without the extensions the tools read (.pcd.bin, .pcd, .ply, .bin,
/// .npy, .png, .jpg, .jpeg); other names lose only their last extension.
std::string inputStem(const std::string& path);

/// \brief Runs body() and turns an escaping exception into "tool: internal error: ..." and exit 1,
/// so no tool ends on an uncaught exception.
int runGuarded(const std::string& tool, const std::function<int()>& body);

}  // namespace pcl_terrain::apps
