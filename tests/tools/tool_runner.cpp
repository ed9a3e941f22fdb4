#include "tool_runner.h"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace pcl_terrain::test {

namespace {
std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}
}  // namespace

std::vector<std::string> ToolRun::outLines() const {
  std::vector<std::string> lines;
  std::istringstream in(out);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) lines.push_back(line);
  return lines;
}

std::vector<nlohmann::json> ToolRun::jsonLines() const {
  std::vector<nlohmann::json> lines;
  for (const std::string& line : outLines()) lines.push_back(nlohmann::json::parse(line));
  return lines;
}

std::vector<std::string> concat(std::vector<std::string> first,
                                const std::vector<std::string>& then) {
  first.insert(first.end(), then.begin(), then.end());
  return first;
}

std::vector<std::string> words(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

ToolRun runTool(const std::string& tool, const std::vector<std::string>& args,
                const RunOptions& options) {
  const std::string dir = makeTempDir("run");
  std::string cmd = "env";
  for (const std::string& v : options.unset_env) cmd += " -u " + quote(v);
  for (const std::string& v : options.set_env) cmd += " " + quote(v);
  cmd += " timeout " + std::to_string(options.timeout_s) + " " + quote(tool);
  for (const auto& a : args) cmd += " " + quote(a);
  cmd +=
      " >" + quote(dir + "/out") + " 2>" + quote(dir + "/err") + " <" + quote(options.stdin_file);
  // fork + wait4 rather than std::system: wait4 reports the peak resident set of the shell and of
  // everything it waited for (env, timeout, the tool), which the hostile-input test bounds.
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  int status = 0;
  struct rusage usage {};
  if (pid < 0 || ::wait4(pid, &status, 0, &usage) != pid) status = 127 << 8;
  ToolRun run;
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  run.peak_rss_kb = usage.ru_maxrss;
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  run.out = readBytes(dir + "/out");
  run.err = readBytes(dir + "/err");
  std::filesystem::remove_all(dir);
  return run;
}

std::string toolPath(const std::string& name) {
#define PCL_TERRAIN_TOOL_PATH(macro, tool) \
  if (name == tool) return macro;
#ifdef PCL_TERRAIN_CLASSIFY_TOOL
  PCL_TERRAIN_TOOL_PATH(PCL_TERRAIN_CLASSIFY_TOOL, "pcl_terrain_classify")
#endif
#ifdef PCL_TERRAIN_MAP_TOOL
  PCL_TERRAIN_TOOL_PATH(PCL_TERRAIN_MAP_TOOL, "pcl_terrain_map")
#endif
#ifdef PCL_TERRAIN_STEPFIELD_TOOL
  PCL_TERRAIN_TOOL_PATH(PCL_TERRAIN_STEPFIELD_TOOL, "pcl_terrain_stepfield")
#endif
#ifdef PCL_TERRAIN_RENDER_TOOL
  PCL_TERRAIN_TOOL_PATH(PCL_TERRAIN_RENDER_TOOL, "pcl_terrain_render")
#endif
#ifdef PCL_TERRAIN_SIMULATE_TOOL
  PCL_TERRAIN_TOOL_PATH(PCL_TERRAIN_SIMULATE_TOOL, "pcl_terrain_simulate")
#endif
#ifdef PCL_TERRAIN_EVAL_TOOL
  PCL_TERRAIN_TOOL_PATH(PCL_TERRAIN_EVAL_TOOL, "pcl_terrain_eval")
#endif
#ifdef PCL_TERRAIN_TEXTON_TOOL
  PCL_TERRAIN_TOOL_PATH(PCL_TERRAIN_TEXTON_TOOL, "pcl_terrain_texton")
#endif
#ifdef PCL_TERRAIN_GROUND_TOOL
  PCL_TERRAIN_TOOL_PATH(PCL_TERRAIN_GROUND_TOOL, "pcl_terrain_ground")
#endif
#undef PCL_TERRAIN_TOOL_PATH
  return {};
}

}  // namespace pcl_terrain::test
