#include <pcl_terrain/apps/printable_text.h>
#include <pcl_terrain/apps/tool_allocator.h>
#include <pcl_terrain/apps/tool_shell.h>

#include <pcl_terrain/common/cloud_io.h>
#include <pcl_terrain/common/json_lines.h>
#include <pcl_terrain/common/version.h>

#include <CLI/CLI.hpp>

#include <filesystem>
#include <iostream>
#include <stdexcept>

namespace pcl_terrain::apps {

namespace {
std::string jsonHelp(const std::string& help) {
  return "JSON Lines on stdout: " + help +
         "; a failed input is {\"file\", \"status\": \"error\", \"error\"}";
}
constexpr const char* kQuietHelp =
    "No progress bar and no summary lines (results and failures still print)";
}  // namespace

ToolShell::ToolShell(std::string name, const std::string& description, std::string schema,
                     const std::string& json_help)
    // A raw string's first line break (R"(\n...) is not part of the text.
    : app_(std::make_unique<CLI::App>(
          description.substr(!description.empty() && description.front() == '\n'), name)),
      name_(std::move(name)),
      schema_(std::move(schema)) {
  app_->set_version_flag("--version", name_ + " " + PCL_TERRAIN_VERSION,
                         "Print the version and exit");
  app_->add_flag("--json", json_, jsonHelp(json_help));
  app_->add_flag("-q,--quiet", quiet_, kQuietHelp);
}

ToolShell::~ToolShell() = default;

CLI::App* ToolShell::addSubcommand(const std::string& name, const std::string& description,
                                   std::string schema, const std::string& json_help) {
  CLI::App* sub = app_->add_subcommand(name, description);
  sub->add_flag("--json", json_, jsonHelp(json_help));
  sub->add_flag("-q,--quiet", quiet_, kQuietHelp);
  subcommands_.emplace_back(sub, std::move(schema));
  return sub;
}

void ToolShell::addCloudInputs(std::vector<std::string>& inputs, const std::string& what) {
  app_->add_option("inputs", inputs,
                   std::string(io::kCloudFormatsHelp) + " " + what +
                       ", or directories (searched recursively, in name order)")
      ->required();
}

void ToolShell::addBatchInputs(std::vector<std::string>& inputs) {
  addCloudInputs(inputs);
  app_->add_option("--threads", threads_,
                   "Inputs processed in parallel (results identical to one thread, printed "
                   "in input order)")
      ->capture_default_str()
      ->check(CLI::Range(1u, 256u));
  app_->add_option(
      "--shard", shard_text_,
      "Take every N-th input starting at the k-th (0-based), as k/N, for job arrays (Slurm: "
      "--shard $SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT)");
}

std::optional<int> ToolShell::parse(int argc, char** argv) {
  try {
    app_->parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app_->exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app_->exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app_->exit(e);
  } catch (const CLI::ParseError& e) {
    // CLI11's own message does not say which program speaks (a batch script runs several); ours
    // starts with the tool's name like every other message. CLI11 has its own exit codes; every
    // pcl_terrain tool says 2 for a usage error.
    return usageError(e.what());
  }
  for (const auto& [sub, schema] : subcommands_)
    if (sub->parsed()) schema_ = schema;
  if (!shard_text_.empty()) {
    try {
      shard_spec_ = io::parseShard(shard_text_);
    } catch (const std::invalid_argument& e) {
      return usageError(std::string("--shard: ") + e.what());
    }
  }
  return std::nullopt;
}

int ToolShell::usageError(const std::string& message) const {
  std::cerr << name_ << ": " << printableLine(message) << "\nRun with --help for the options.\n";
  return 2;
}

void ToolShell::note(const std::string& message) const {
  std::cerr << name_ << ": " << printableLine(message) << "\n";
}

nlohmann::json ToolShell::record() const {
  return io::newRecord(schema_);
}

void ToolShell::emit(const nlohmann::json& record) const {
  std::cout << io::toJsonLine(record) << "\n";
}

void ToolShell::reportFailure(const std::string& file, const std::string& error) {
  failed_ = true;
  if (json_)
    emit(io::failureRecord(schema_, file, error));
  else
    std::cerr << name_ << ": " << printableLine(file + ": " + error) << "\n";
}

bool ToolShell::reportInputErrors(const io::InputList& list) {
  for (const auto& [arg, reason] : list.errors) reportFailure(arg, reason);
  if (!quiet_)
    for (const auto& [arg, remark] : list.notes) note(arg + ": " + remark);
  return !list.errors.empty();
}

std::unique_ptr<ProgressBar> ToolShell::progress(std::size_t total) const {
  return std::make_unique<ProgressBar>(total, !quiet_);
}

std::string inputStem(const std::string& path) {
  std::string name = std::filesystem::path(path).filename().string();
  for (const char* ext : {".pcd.bin", ".pcd", ".ply", ".bin", ".npy", ".png", ".jpg", ".jpeg"}) {
    const std::string e(ext);
    if (name.size() > e.size() && name.compare(name.size() - e.size(), e.size(), e) == 0)
      return name.substr(0, name.size() - e.size());
  }
  const auto dot = name.rfind('.');
  return dot == std::string::npos || dot == 0 ? name : name.substr(0, dot);
}

std::string OutputNames::claim(const std::string& path) {
  const std::string stem = inputStem(path);
  for (int n = ++seen_[stem];; n = ++seen_[stem]) {
    const std::string name = n == 1 ? stem : stem + "_" + std::to_string(n);
    // "scan_2" may itself be an input's stem: take it only if nobody has it yet.
    if (n == 1 || seen_.emplace(name, 1).second) return name;
  }
}

int runGuarded(const std::string& tool, const std::function<int()>& body) {
  configureToolAllocator();
  try {
    return body();
  } catch (const std::exception& e) {
    std::cerr << tool << ": internal error: " << e.what() << "\n";
  } catch (...) {
    std::cerr << tool << ": internal error (unknown exception)\n";
  }
  return 1;
}

}  // namespace pcl_terrain::apps
