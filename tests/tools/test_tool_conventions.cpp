// The conventions every tool shares (apps/common/tool_shell.h), checked on each built tool:
// --version, --help, exit 2 for a usage error, the one failure shape for bad inputs with the batch
// going on, and the same output on every run and for any --threads.
#include "tool_inputs.h"
#include "tool_runner.h"

#include <pcl_terrain/common/angles.h>
#include <pcl_terrain/common/cloud_io.h>
#include <pcl_terrain/common/version.h>
#include <pcl_terrain/sim/scene_library.h>
#include <pcl_terrain/sim/simulator.h>

#include <pcl/common/io.h>
#include <pcl/io/pcd_io.h>

#ifdef PCL_TERRAIN_TEXTON_TOOL
#include <pcl_terrain/texton/image_io.h>
#endif

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace pcl_terrain;
using namespace pcl_terrain::test;
namespace fs = std::filesystem;

namespace {

// What a tool needs around its inputs, and what it promises.
struct ToolCase {
  std::string tool;                  // binary name
  std::string schema;                // its records' "schema"
  std::vector<std::string> options;  // what it needs besides inputs (placeholders {dir})
  bool takes_cloud_inputs = true;    // positional point-cloud inputs
  bool has_threads = false;          // --threads / --shard
  std::string input_ext =
      ".pcd";  // .png: photo inputs (texton), and {dir}/model.json trained first
};

std::vector<ToolCase> cases() {
  return {{"pcl_terrain_classify", "classify/1", {"--sensor-pitch", "20"}, true, true},
          {"pcl_terrain_stepfield",
           "stepfield/1",
           {"--sensor-height", "0.75", "--sensor-pitch", "40"},
           true,
           true},
          {"pcl_terrain_map",
           "map/1",
           {"--sensor-height", "0.75", "--sensor-pitch", "40"},
           true,
           false},
          {"pcl_terrain_render",
           "render/1",
           {"--histogram", "--export-csv", "-o", "{dir}/views"},
           true,
           false},
          {"pcl_terrain_simulate",
           "simulate/1",
           {"--scene", "lab_floor", "-o", "{dir}/sim.pcd"},
           false,
           false},
          {"pcl_terrain_eval", "eval/1", {"--run", "--angle-resolution", "45"}, false, false},
          {"pcl_terrain_ground",
           "ground/1",
           {"--sensor-height", "0.75", "--sensor-pitch", "40"},
           true,
           true},
          {"pcl_terrain_texton",
           "texton-classify/1",
           {"classify", "-m", "{dir}/model.json"},
           true,
           false,
           ".png"}};
}

std::vector<std::string> expand(std::vector<std::string> args, const std::string& dir) {
  for (std::string& a : args)
    if (a.rfind("{dir}", 0) == 0) a = dir + a.substr(5);
  return args;
}

// Records without the fields that measure time, for comparing runs.
nlohmann::json withoutTimes(nlohmann::json j) {
  if (j.is_object()) {
    nlohmann::json out = nlohmann::json::object();
    for (auto& [key, value] : j.items()) {
      const bool time = key.size() > 3 && key.compare(key.size() - 3, 3, "_ms") == 0;
      if (!time) out[key] = withoutTimes(value);
    }
    return out;
  } else if (j.is_array()) {
    for (auto& v : j) v = withoutTimes(v);
  }
  return j;
}

class ToolConventions : public ::testing::TestWithParam<ToolCase> {
 protected:
  void SetUp() override {
    if (toolPath(GetParam().tool).empty()) GTEST_SKIP() << GetParam().tool << " is not built";
    tool_ = toolPath(GetParam().tool);
    dir_ = makeTempDir("conventions");
    std::ofstream(input("garbage")) << "this is not a point cloud\n";
    if (GetParam().input_ext == ".png") return writePhotosAndModel();
    writeStepfieldFrame(path("a.pcd"));
    writeStepfieldFrame(path("b.pcd"));
  }
  // 48 px stripes as a.png and b.png, and a model trained on stripes and smooth gradients.
  void writePhotosAndModel() {
#ifdef PCL_TERRAIN_TEXTON_TOOL
    auto photo = [](const std::string& file, bool stripes, int seed) {
      constexpr int kSide = 48;
      std::vector<std::uint8_t> rgb(kSide * kSide * 3);
      for (int y = 0; y < kSide; ++y)
        for (int x = 0; x < kSide; ++x) {
          const int v = stripes ? ((x + seed) / 3 % 2 ? 200 : 50) : 60 + 2 * y + seed;
          for (int c = 0; c < 3; ++c) rgb[(y * kSide + x) * 3 + c] = static_cast<std::uint8_t>(v);
        }
      texton::writeRgbPng(file, kSide, kSide, rgb);
    };
    photo(input("a"), true, 0);
    photo(input("b"), true, 0);
    for (const char* cls : {"stripes", "smooth"})
      for (int i = 0; i < 2; ++i) {
        fs::create_directories(path("train/") + cls);
        photo(path("train/") + cls + "/" + std::to_string(i) + ".png",
              std::string(cls) == "stripes", i);
      }
    const ToolRun r = runTool(tool_, {"train", path("train"), "-o", path("model.json"), "--samples",
                                      "100", "--textons", "8"});
    ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
#endif
  }
  void TearDown() override {
    if (!dir_.empty()) fs::remove_all(dir_);
  }
  std::string path(const std::string& name) const {
    return (fs::path(dir_) / name).string();
  }
  // An input file of the tool's kind: input("a") is a.pcd, or a.png for photo tools.
  std::string input(const std::string& stem) const {
    return path(stem + GetParam().input_ext);
  }
  // The tool's options plus the given inputs (or, for tools without cloud inputs, their own).
  std::vector<std::string> args(const std::vector<std::string>& inputs,
                                const std::vector<std::string>& extra = {}) {
    std::vector<std::string> a = expand(GetParam().options, dir_);
    if (GetParam().tool == "pcl_terrain_eval")
      a.push_back(manifest(inputs));
    else if (GetParam().takes_cloud_inputs)
      a.insert(a.end(), inputs.begin(), inputs.end());
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  }
  // A manifest naming the inputs as snapshots (floor truth; eval only needs them to load).
  std::string manifest(const std::vector<std::string>& inputs) {
    std::ofstream m(path("manifest.jsonl"));
    for (const std::string& f : inputs)
      m << nlohmann::json{{"file", f},
                          {"dataset", "d"},
                          {"scene", "stepfield"},
                          {"class", "obstacle"},
                          {"passable", false},
                          {"frame", "sensor"},
                          {"sensor_height_m", 0.75},
                          {"pitch_deg", 40.0},
                          {"sensor", "sr3000"}}
               .dump()
        << "\n";
    return path("manifest.jsonl");
  }
  std::string tool_, dir_;
};

TEST_P(ToolConventions, VersionPrintsTheProjectVersion) {
  const ToolRun r = runTool(tool_, {"--version"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, GetParam().tool + " " + PCL_TERRAIN_VERSION + "\n");
}

TEST_P(ToolConventions, HelpListsTheSharedOptions) {
  const ToolRun r = runTool(tool_, {"--help"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  for (const char* option : {"--help", "--version", "--json", "--quiet"})
    EXPECT_NE(r.out.find(option), std::string::npos) << option;
  if (GetParam().has_threads) {
    for (const char* option : {"--threads", "--shard"})
      EXPECT_NE(r.out.find(option), std::string::npos) << option;
  }
  // Every cloud tool names the formats the one loader reads, in the same words.
  if (GetParam().takes_cloud_inputs && GetParam().input_ext == ".pcd") {
    EXPECT_NE(r.out.find(pcl_terrain::io::kCloudFormatsHelp), std::string::npos) << r.out;
  }
}

TEST_P(ToolConventions, UsageErrorsExitTwoAndPointToHelp) {
  const ToolRun r = runTool(tool_, args({input("a")}, {"--no-such-option"}));
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.err.find("--help"), std::string::npos) << r.err;
  // The message names the tool, then what was wrong (CLI11's own text, which names the option).
  EXPECT_EQ(r.err.rfind(GetParam().tool + ": ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find("--no-such-option"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST_P(ToolConventions, BadInputsGetTheOneFailureShapeAndTheBatchGoesOn) {
  if (GetParam().tool == "pcl_terrain_simulate") {
    // Its input is a scene, not a file: a destination it cannot write is its bad input.
    const std::string inside_a_file = path("garbage.pcd") + "/x.pcd";
    const ToolRun r = runTool(tool_, {"--scene", "lab_floor", "-o", inside_a_file, "--json"});
    EXPECT_EQ(r.exit_code, 1) << r.err;
    const auto lines = r.jsonLines();
    ASSERT_EQ(lines.size(), 1u) << r.out;
    EXPECT_EQ(lines[0]["schema"], "simulate/1");
    EXPECT_EQ(lines[0]["status"], "error");
    EXPECT_EQ(lines[0]["file"], inside_a_file);
    EXPECT_NE(lines[0]["error"].get<std::string>().find("Not a directory"), std::string::npos)
        << r.out;
    return;
  }
  const ToolRun r =
      runTool(tool_, args({input("missing"), input("garbage"), input("a")}, {"--json"}));
  EXPECT_EQ(r.exit_code, 1) << r.err;
  std::size_t failures = 0, others = 0;
  for (const nlohmann::json& j : r.jsonLines()) {
    EXPECT_EQ(j["schema"], GetParam().schema) << j;
    if (j["status"] == "error") {
      ++failures;
      ASSERT_TRUE(j.contains("file") && j["file"].is_string()) << j;
      ASSERT_TRUE(j.contains("error") && j["error"].is_string() &&
                  !j["error"].get<std::string>().empty())
          << j;
      const std::string file = j["file"];
      const std::string ext = GetParam().input_ext;
      EXPECT_TRUE(file.find("missing" + ext) != std::string::npos ||
                  file.find("garbage" + ext) != std::string::npos)
          << j;
    } else {
      ++others;
      // Every record says how its input went, in the one vocabulary (common/status.h).
      EXPECT_TRUE(j.contains("status") &&
                  (j["status"] == "ok" || j["status"] == "insufficient_data"))
          << j;
    }
  }
  EXPECT_EQ(failures, 2u) << r.out;
  EXPECT_GE(others, 1u) << "the good input is still processed: " << r.out;
}

// Issue 30: a file called "x\nforged.pcd: floor passable" printed as it is forged a result line
// in text mode. Names are printed with their control characters escaped (printable_text.h).
TEST_P(ToolConventions, AFileNameCannotForgeALineInTextMode) {
  if (GetParam().tool == "pcl_terrain_simulate") GTEST_SKIP() << "takes no input files";
  const std::string ext = GetParam().input_ext;
  const std::string good = path("x\nforged_good" + ext + ": floor passable" + ext);
  const std::string bad = path("y\rforged_bad" + ext);
  fs::copy_file(input("a"), good);
  fs::copy_file(input("garbage"), bad);
  const ToolRun r = runTool(tool_, args({good, bad}));
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  for (const std::string& text : {r.out, r.err}) {
    EXPECT_EQ(text.find('\r'), std::string::npos) << text;
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);) {
      EXPECT_NE(line.rfind("forged", 0), 0u) << "a forged line: " << line;
    }
  }
  EXPECT_NE(r.err.find("y\\rforged_bad" + ext + ": "), std::string::npos) << r.err;
  if (GetParam().tool != "pcl_terrain_eval") {  // eval prints a report, not a line per input
    EXPECT_NE(r.out.find("x\\nforged_good" + ext + ": floor passable" + ext + ": "),
              std::string::npos)
        << r.out;
  }
}

// Issue 30: ground's RSS crept with the number of inputs (313 MB after 160,000 files of 200
// points: every input's emptied outcome kept its name's buffer, and the heap fragmented around
// them). What a long batch may keep per input is its name in the input list (about 250 B here);
// 20,000 inputs may take at most 700 B each more than 2,000 (ground took 1,550 before the fix).
TEST_P(ToolConventions, LongBatchesKeepNothingPerInputButItsName) {
  if (!GetParam().has_threads) GTEST_SKIP() << "not a batch tool over independent inputs";
  const std::string one = path("one.pcd");
  {
    std::ofstream pcd(one, std::ios::binary);
    pcd << "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH "
           "200\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 200\nDATA ascii\n";
    for (int i = 0; i < 200; ++i)
      pcd << 1.0 + 0.04 * (i % 20) << " " << -0.4 + 0.08 * (i / 20) << " -0.75\n";
  }
  auto peakKb = [&](int inputs) {
    const std::string folder = path("batch" + std::to_string(inputs));
    fs::create_directories(folder);
    for (int i = 0; i < inputs; ++i)  // copies: links to one file are one input (input_files.h)
      fs::copy_file(one, folder + "/f" + std::to_string(100000 + i) + ".pcd");
    const ToolRun r = runTool(tool_, args({folder}, {"--json", "-q"}));
    EXPECT_EQ(r.exit_code, 0) << r.err.substr(0, 500);
    EXPECT_EQ(r.outLines().size(), static_cast<std::size_t>(inputs));
    return r.peak_rss_kb;
  };
  const long small = peakKb(2000), large = peakKb(20000);
  const double bytes_per_input = (large - small) * 1024.0 / 18000.0;
  std::printf("[ rss ] %s: %ld KiB for 2,000 inputs, %ld KiB for 20,000: %.0f B per input\n",
              GetParam().tool.c_str(), small, large, bytes_per_input);
  EXPECT_LT(bytes_per_input, 700.0);
}

TEST_P(ToolConventions, SameOutputOnEveryRunAndForAnyThreads) {
  const std::vector<std::string> inputs{input("a"), input("b")};
  std::vector<nlohmann::json> runs;
  // Three runs as they come, then --threads 1 and 2 where the tool has them (issue 15).
  std::vector<std::vector<std::string>> variants{args(inputs, {"--json"}), args(inputs, {"--json"}),
                                                 args(inputs, {"--json"})};
  if (GetParam().has_threads) {
    variants.push_back(args(inputs, {"--json", "--threads", "1"}));
    variants.push_back(args(inputs, {"--json", "--threads", "2"}));
  }
  for (const auto& a : variants) {
    const ToolRun r = runTool(tool_, a);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    nlohmann::json all = nlohmann::json::array();
    for (const nlohmann::json& j : r.jsonLines()) all.push_back(withoutTimes(j));
    ASSERT_FALSE(all.empty()) << r.out;
    runs.push_back(all);
  }
  for (std::size_t i = 1; i < runs.size(); ++i) EXPECT_EQ(runs[i], runs[0]) << "run " << i;
}

std::string caseName(const ::testing::TestParamInfo<ToolCase>& info) {
  return info.param.tool;
}

}  // namespace

// Names the case in ctest's list instead of its bytes.
namespace {
void PrintTo(const ToolCase& c, std::ostream* os) {
  *os << c.tool;
}

INSTANTIATE_TEST_SUITE_P(EveryTool, ToolConventions, ::testing::ValuesIn(cases()), caseName);

}  // namespace
