// pcl_terrain_simulate and pcl_terrain_eval end to end: outputs, exit codes, errors that name the
// item.
#include "tool_runner.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;

// stdout and stderr together: these tests look for a name in whichever the tool used.
struct MergedRun {
  int code = -1;
  std::string out;
};
MergedRun runMerged(const std::string& command) {
  const std::vector<std::string> w = pcl_terrain::test::words(command);
  const pcl_terrain::test::ToolRun r =
      pcl_terrain::test::runTool(w.front(), std::vector<std::string>(w.begin() + 1, w.end()));
  return {r.exit_code, r.out + r.err};
}

fs::path tempDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() /
                     ("pcl_terrain_sim_cli_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

const std::string kSim = pcl_terrain::test::toolPath("pcl_terrain_simulate");
const std::string kEval = pcl_terrain::test::toolPath("pcl_terrain_eval");

TEST(SimCli, SingleSceneWritesPcdAndSidecar) {
  const fs::path d = tempDir("single");
  const MergedRun r = runMerged(
      kSim + " --scene ramp --param angle=20 --param distance=0.6 --sensor sr3000 --seed 7 -o " +
      (d / "ramp.pcd").string());
  ASSERT_EQ(r.code, 0) << r.out;
  ASSERT_TRUE(fs::exists(d / "ramp.pcd"));
  std::ifstream in(d / "ramp.json");
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["scene"], "ramp");
  EXPECT_EQ(j["sensor"], "sr3000");
  EXPECT_EQ(j["seed"], 7);
  EXPECT_EQ(j["class"], "ramp");
  EXPECT_EQ(j["passable"], true);
  EXPECT_EQ(j["params"]["angle"], "20");
  EXPECT_EQ(j["width"], 176);
  EXPECT_EQ(j["height"], 144);
  fs::remove_all(d);
}

// A file output's folder must exist, as for every other tool (issue 26: simulate -o created it):
// refused before rendering, nothing made.
TEST(SimCli, OutputIntoAMissingFolderIsRefused) {
  const fs::path d = tempDir("missing_folder");
  const std::string out = (d / "a" / "b" / "ramp.pcd").string();
  const MergedRun r = runMerged(kSim + " --scene ramp --sensor sr3000 -o " + out);
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.out.find(out + ": cannot write (output directory '" + (d / "a" / "b").string() +
                       "' does not exist)"),
            std::string::npos)
      << r.out;
  EXPECT_FALSE(fs::exists(d / "a"));
  fs::remove_all(d);
}

TEST(SimCli, BadOptionsExitTwoABadSpecFileExitsOne) {
  const fs::path d = tempDir("bad");
  const std::string o = " -o " + (d / "x.pcd").string();
  struct Case {
    std::string args, message;
  };
  for (const Case& c : {Case{"--scene volcano", "unknown scene 'volcano'"},
                        Case{"--scene ramp --sensor kinect", "unknown sensor 'kinect'"},
                        Case{"--scene ramp --param width=-1", "'width'"},
                        Case{"--scene ramp --param angle", "not name=value"},
                        Case{"--scene ramp --sensor-height -0.2", "height"}}) {
    const MergedRun r = runMerged(kSim + " " + c.args + o);
    EXPECT_EQ(r.code, 2) << c.args << ": " << r.out;
    EXPECT_NE(r.out.find(c.message), std::string::npos) << c.args << ": " << r.out;
  }
  std::ofstream(d / "spec.json")
      << R"({"datasets":[{"name":"a","sensor":"usarsim_tof","scenes":[{"scene":"moon","count":2}]}]})";
  const MergedRun r =
      runMerged(kSim + " --dataset " + (d / "spec.json").string() + " -o " + (d / "out").string());
  EXPECT_EQ(r.code, 1) << "a bad spec is a failed input, named: " << r.out;
  EXPECT_NE(r.out.find("spec.json"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("unknown scene 'moon'"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(d / "out" / "manifest.jsonl"));  // validated before anything is written
  fs::remove_all(d);
}

TEST(SimCli, DatasetManifestAndEvaluationWithAMissingFile) {
  const fs::path d = tempDir("dataset");
  std::ofstream(d / "spec.json") << R"({"seed": 3, "datasets":[{"name":"p","sensor":"usarsim_tof",
      "scenes":[{"scene":"regolith","tag":"A","count":3},{"scene":"wall","tag":"W","count":2}]}]})";
  const MergedRun r = runMerged(kSim + " -q --dataset " + (d / "spec.json").string() + " -o " +
                                (d / "out").string());
  ASSERT_EQ(r.code, 0) << r.out;
  std::ifstream in(d / "out" / "manifest.jsonl");
  std::string line;
  std::vector<nlohmann::json> lines;
  while (std::getline(in, line)) lines.push_back(nlohmann::json::parse(line));
  ASSERT_EQ(lines.size(), 5u);
  for (const auto& j : lines) {
    for (const char* key : {"file", "dataset", "scene", "class", "passable", "sensor"})
      EXPECT_TRUE(j.contains(key)) << key;
    EXPECT_TRUE(fs::exists(d / "out" / j["file"].get<std::string>()));
  }
  EXPECT_EQ(lines[0]["class"], "floor");
  EXPECT_EQ(lines[4]["class"], "obstacle");
  // One line points at a missing file, one does not parse: both named, the rest evaluated, exit 1.
  {
    std::ofstream app(d / "out" / "manifest.jsonl", std::ios::app);
    app << R"({"file":"p/gone.pcd","dataset":"p","scene":"regolith","class":"floor","passable":true})"
        << "\n"
        << "this is not json\n";
  }
  const MergedRun e =
      runMerged(kEval + " " + (d / "out" / "manifest.jsonl").string() +
                " --run --angle-resolution 15 --json-file " + (d / "eval.json").string());
  EXPECT_EQ(e.code, 1) << e.out;
  EXPECT_NE(e.out.find("gone.pcd"), std::string::npos) << e.out;
  EXPECT_NE(e.out.find("manifest.jsonl:7"), std::string::npos) << e.out;
  std::ifstream ej(d / "eval.json");
  const auto rep = nlohmann::json::parse(ej);
  EXPECT_EQ(rep["overall"]["hough@15"]["evaluated"], 5);  // the five good snapshots
  EXPECT_EQ(rep["overall"]["hough@15"]["excluded"], 1);   // the missing one
  // In JSON Lines the failures come first, each its own record, and the report last.
  const MergedRun jl = runMerged(kEval + " " + (d / "out" / "manifest.jsonl").string() +
                                 " --run --angle-resolution 15 --json");
  EXPECT_EQ(jl.code, 1) << jl.out;
  std::vector<std::string> statuses;
  std::istringstream lines_in(jl.out);
  for (std::string l; std::getline(lines_in, l);)
    if (!l.empty() && l[0] == '{') statuses.push_back(nlohmann::json::parse(l)["status"]);
  EXPECT_EQ(statuses, (std::vector<std::string>{"error", "error", "ok"})) << jl.out;
  fs::remove_all(d);
}

}  // namespace
