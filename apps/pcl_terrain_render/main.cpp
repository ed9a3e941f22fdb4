// pcl_terrain_render: pictures of the Hough classifier's parameter space, one set per input cloud.
// Thin: parse, expand inputs, hand each to renderOne(), print one line (or record) per file.
#include "render_cli.h"
#include "render_job.h"
#include <pcl_terrain/apps/printable_text.h>

#include <pcl_terrain/common/cloud_io.h>
#include <pcl_terrain/common/input_files.h>

#include <pcl/console/print.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <system_error>

using namespace pcl_terrain;
using namespace pcl_terrain::apps;

namespace {
constexpr const char* kTool = "pcl_terrain_render";
// The opening of --help: what the tool does and in which frames.
constexpr const char* kDescription = R"(
pcl_terrain_render: off-screen pictures of the Hough plane classifier's parameter space.
Views: --histogram (flattened histogram, seed 000 Fig. 9), --volume (iso-contours on planes
normal to d, Fig. 10/11; needs OpenGL, so an X display: run under xvfb-run -a), --sorted (bins
sorted by hits, seed 001 Fig. 6), --cloud (points by label from the sensor). The other views
and the exports need no display. Files: OUT_DIR/<input stem>_<view>.png, _hough.vti, _hough.csv.
Exit: 0 all good, 1 some inputs failed (each named), 2 usage error or no display for --volume.)";
// What one --json record holds.
constexpr const char* kJsonHelp =
    "one render/1 record per input (class, passable, points, outputs: the files written, time_ms "
    "per stage)";

double round3(double v) {
  return std::round(v * 1000.0) / 1000.0;
}

// The render/1 record; keys follow pcl_terrain_classify's where they mean the same.
nlohmann::json toJson(nlohmann::json j, const std::string& file, const JobReport& rep) {
  j["file"] = file;
  j["status"] = toString(rep.status);
  if (rep.status != Status::Ok) j["error"] = rep.error;
  if (rep.classify_ms > 0.0) {
    j["class"] =
        rep.terrain_class.empty() ? nlohmann::json(nullptr) : nlohmann::json(rep.terrain_class);
    j["passable"] = rep.passable;
    j["points"] = rep.points;
  }
  j["outputs"] = rep.written;
  nlohmann::json stages = nlohmann::json::object();
  for (const auto& [name, ms] : rep.stage_ms) stages[name] = round3(ms);
  j["time_ms"] = {
      {"classify", round3(rep.classify_ms)}, {"render", round3(rep.render_ms)}, {"files", stages}};
  return j;
}

int runRender(int argc, char** argv) {
  ToolShell shell(kTool, kDescription, "render/1", kJsonHelp);
  RenderRequest request;
  if (const std::optional<int> exit_code = parseCommandLine(shell, argc, argv, request))
    return *exit_code;
  // Our own checks name every bad file in one line; PCL's warnings would only repeat them.
  pcl::console::setVerbosityLevel(pcl::console::L_ERROR);

  // Checked before any work: VTK aborts the process on a failed X connection, we never try.
  bool display_missing = false;
  std::string no_display;
  if (request.volume && !volumeDisplayAvailable(no_display)) {
    shell.note(no_display + " (--volume needs OpenGL)");
    display_missing = true;
    if (!request.histogram && !request.sorted && !request.cloud && !request.export_vti &&
        !request.export_csv)
      return 2;
  }
  std::error_code ec;
  std::filesystem::create_directories(request.out_dir, ec);
  if (!std::filesystem::is_directory(request.out_dir))
    return shell.usageError("output directory '" + request.out_dir + "' cannot be created" +
                            (ec ? ": " + ec.message() : std::string()));

  const io::InputList inputs = io::expandInputs(request.inputs, io::cloudExtensions());
  shell.reportInputErrors(inputs);
  OutputNames names;
  const auto progress = shell.progress(inputs.files.size());
  for (std::size_t i = 0; i < inputs.files.size(); ++i) {
    const std::string& file = inputs.files[i];
    const JobReport rep = renderOne(file, names.claim(file), request, !display_missing);
    progress->clear();
    if (shell.json()) {
      if (rep.status != Status::Ok) shell.markFailed();
      shell.emit(toJson(shell.record(), file, rep));
    } else if (rep.status != Status::Ok) {
      shell.reportFailure(file, rep.error);
    } else if (!shell.quiet()) {
      std::printf("%s: %s, %zu files [done, %.1f ms classify + %.1f ms render : %zu points]\n",
                  printableLine(file).c_str(), rep.summary.c_str(), rep.written.size(),
                  rep.classify_ms, rep.render_ms, rep.points);
      if (request.verbose)
        for (const auto& [name, ms] : rep.stage_ms)
          std::printf("  %s [done, %.1f ms]\n", printableLine(name).c_str(), ms);
    }
    std::fflush(stdout);
    progress->update(i + 1);
  }
  progress->clear();
  if (display_missing) return 2;
  return shell.exitCode();
}
}  // namespace

int main(int argc, char** argv) {
  return runGuarded(kTool, [&] { return runRender(argc, argv); });
}
