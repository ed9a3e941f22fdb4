// pcl_terrain_render: pictures of the Hough classifier's parameter space, one set per input cloud.
// Thin: parse, expand inputs, hand each to renderOne(), print one line per file.
#include "render_cli.h"
#include "render_job.h"

#include <pcl_terrain/common/input_files.h>
#include <pcl_terrain/viz/display.h>

#include <pcl/console/print.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <system_error>

using namespace pcl_terrain;

namespace {

// "scan_01.pcd" -> "scan_01", "a.pcd.bin" -> "a"; a repeated stem gets "_2", "_3", ...
std::string uniqueStem(const std::string& path, std::map<std::string, int>& seen) {
  std::string stem = std::filesystem::path(path).filename().string();
  const auto dot = stem.find('.');
  if (dot != std::string::npos && dot > 0) stem.resize(dot);
  const int n = ++seen[stem];
  return n == 1 ? stem : stem + "_" + std::to_string(n);
}

// One JSON Lines object; keys follow pcl_terrain_classify's where they mean the same.
std::string jsonLine(const std::string& file, const render_app::JobReport& rep) {
  nlohmann::json j;
  j["file"] = file;
  j["ok"] = rep.ok;
  if (!rep.ok) j["error"] = rep.error;
  if (!rep.status.empty()) {
    j["status"] = rep.status;
    j["class"] = rep.terrain_class.empty() ? nlohmann::json(nullptr) : nlohmann::json(rep.terrain_class);
    j["passable"] = rep.passable;
    j["points"] = rep.points;
  }
  j["written"] = rep.written;
  nlohmann::json stages = nlohmann::json::object();
  for (const auto& [name, ms] : rep.stage_ms) stages[name] = std::round(ms * 1000.0) / 1000.0;
  j["time_ms"] = {{"classify", std::round(rep.classify_ms * 1000.0) / 1000.0},
                  {"render", std::round(rep.render_ms * 1000.0) / 1000.0},
                  {"files", stages}};
  return j.dump();
}

}  // namespace

int main(int argc, char** argv) {
  render_app::RenderRequest request;
  const render_app::ParseResult parsed = render_app::parseCommandLine(argc, argv, request);
  if (!parsed.run) return parsed.exit_code;
  // Our own checks name every bad file in one line; PCL's warnings would only repeat them.
  pcl::console::setVerbosityLevel(pcl::console::L_ERROR);

  // Checked before any work: VTK aborts the process on a failed X connection, we never try.
  bool display_missing = false;
  if (request.volume && !viz::openGlAvailable()) {
    std::cerr << "pcl_terrain_render: " << viz::kNoDisplayMessage << " (--volume needs OpenGL)\n";
    display_missing = true;
    if (!request.histogram && !request.sorted && !request.cloud && !request.export_vti && !request.export_csv)
      return 2;
  }
  std::error_code ec;
  std::filesystem::create_directories(request.out_dir, ec);
  if (!std::filesystem::is_directory(request.out_dir)) {
    std::cerr << "pcl_terrain_render: output directory '" << request.out_dir << "' cannot be created"
              << (ec ? ": " + ec.message() : std::string()) << "\n";
    return 2;
  }

  const io::InputList inputs = io::expandInputs(request.inputs, {".pcd", ".ply", ".bin", ".npy"});
  bool failed = false;
  for (const auto& [arg, why] : inputs.errors) {
    std::cerr << "pcl_terrain_render: " << arg << ": " << why << "\n";
    if (request.json) std::cout << nlohmann::json{{"file", arg}, {"ok", false}, {"error", why}}.dump() << std::endl;
    failed = true;
  }
  std::map<std::string, int> stems;
  for (const std::string& file : inputs.files) {
    const render_app::JobReport rep = render_app::renderOne(file, uniqueStem(file, stems), request, !display_missing);
    if (!rep.ok) {
      std::cerr << "pcl_terrain_render: " << file << ": " << rep.error << "\n";
      failed = true;
    }
    if (request.json) {
      std::cout << jsonLine(file, rep) << std::endl;
      continue;
    }
    if (!rep.ok) continue;
    if (!request.quiet) {
      std::printf("%s: %s, %zu files [done, %.1f ms classify + %.1f ms render : %zu points]\n", file.c_str(),
                  rep.summary.c_str(), rep.written.size(), rep.classify_ms, rep.render_ms, rep.points);
      if (request.verbose)
        for (const auto& [name, ms] : rep.stage_ms) std::printf("  %s [done, %.1f ms]\n", name.c_str(), ms);
      std::fflush(stdout);
    }
  }
  if (display_missing) return 2;
  return failed ? 1 : 0;
}
