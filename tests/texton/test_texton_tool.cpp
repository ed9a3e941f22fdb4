// pcl_terrain_texton end to end on synthetic PNGs: train, classify --json, eval, bad inputs.
#include <pcl_terrain/texton/image_io.h>

#include "synthetic_textures.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <utility>
#include <algorithm>
#include <sys/wait.h>

using namespace pcl_terrain::texton;
namespace fs = std::filesystem;

namespace {

struct ToolRun {
  int code = -1;
  std::string out;
};

// Runs the tool with stderr folded into stdout.
ToolRun run(const std::string& args) {
  ToolRun r;
  FILE* p = ::popen((std::string(TEXTON_TOOL) + " " + args + " 2>&1").c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf;
  while (std::fgets(buf.data(), buf.size(), p)) r.out += buf.data();
  const int status = ::pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

void writeGray(const fs::path& path, const GrayImage& g) {
  std::vector<std::uint8_t> rgb(g.size() * 3);
  for (std::size_t i = 0; i < g.size(); ++i)
    rgb[i * 3] = rgb[i * 3 + 1] = rgb[i * 3 + 2] =
        static_cast<std::uint8_t>(std::lround(std::clamp(g.data[i], 0.0f, 1.0f) * 255.0f));
  writeRgbPng(path.string(), g.width, g.height, rgb);
}

class TextonTool : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("texton_tool_" + std::to_string(::getpid()));
    const auto classes = test::textureClasses();
    for (std::size_t c = 0; c < 4; ++c)
      for (int i = 0; i < 4; ++i) {
        fs::create_directories(dir_ / "train" / classes[c].name);
        fs::create_directories(dir_ / "test" / classes[c].name);
        writeGray(dir_ / "train" / classes[c].name / (std::to_string(i) + ".png"),
                  classes[c].make(48, 100 * c + i));
        writeGray(dir_ / "test" / classes[c].name / (std::to_string(i) + ".png"),
                  classes[c].make(48, 9000 + 100 * c + i));
      }
    model_ = (dir_ / "model.json").string();
  }
  void TearDown() override { fs::remove_all(dir_); }
  // classify --json's records: how many, and how many name their photo's class (its folder);
  // each record's best distance must be at most its second.
  static std::pair<int, int> tallyClassify(const std::string& out) {
    std::istringstream lines(out);
    int records = 0, correct = 0;
    for (std::string line; std::getline(lines, line);) {
      const auto j = nlohmann::json::parse(line);
      ++records;
      const std::string truth =
          fs::path(j.at("file").get<std::string>()).parent_path().filename().string();
      correct += j.at("label") == truth;
      EXPECT_LE(j.at("best_distance").get<double>(), j.at("second_distance").get<double>());
    }
    return {records, correct};
  }
  fs::path dir_;
  std::string model_;
};

TEST_F(TextonTool, TrainClassifyEval) {
  const ToolRun t =
      run("train " + (dir_ / "train").string() + " -o " + model_ + " --samples 200 --textons 24");
  ASSERT_EQ(t.code, 0) << t.out;
  const ToolRun c = run("classify -m " + model_ + " --json " + (dir_ / "test").string());
  ASSERT_EQ(c.code, 0) << c.out;
  const auto [n, ok] = tallyClassify(c.out);
  EXPECT_EQ(n, 16);
  EXPECT_GE(ok, 15) << c.out;
  const std::string csv = (dir_ / "cm.csv").string();
  const ToolRun e = run("eval -m " + model_ + " " + (dir_ / "test").string() + " --csv " + csv);
  EXPECT_EQ(e.code, 0) << e.out;
  EXPECT_NE(e.out.find("recognition rate"), std::string::npos);
  EXPECT_NE(e.out.find("model " + model_ + " on " + (dir_ / "test").string()), std::string::npos)
      << e.out;
  EXPECT_TRUE(fs::exists(csv));
  const ToolRun j = run("eval -m " + model_ + " --json " + (dir_ / "test").string());
  ASSERT_EQ(j.code, 0) << j.out;
  EXPECT_EQ(nlohmann::json::parse(j.out).at("classifications"), 16) << j.out;  // every photo once
  fs::create_directories(dir_ / "empty");
  const ToolRun none = run("eval -m " + model_ + " " + (dir_ / "empty").string());
  EXPECT_EQ(none.code, 1) << none.out;
  EXPECT_NE(none.out.find("no readable image"), std::string::npos) << none.out;
}

// --method textonboost: train, classify (JSON, per-pixel label maps), eval -m; the model file
// decides classify's method, and a --method that contradicts it is a usage error.
TEST_F(TextonTool, TextonBoostTrainClassifyEval) {
  const std::string small =
      " --tb-max-side 48 --tb-textons 12 --tb-rounds 40 --tb-pool 200 --tb-box 12 "
      "--tb-train-stride 4";
  const ToolRun t =
      run("train " + (dir_ / "train").string() + " -o " + model_ + " --method textonboost" + small);
  ASSERT_EQ(t.code, 0) << t.out;
  EXPECT_NE(t.out.find("textonboost 12 textons, 40 learners"), std::string::npos) << t.out;
  const fs::path maps = dir_ / "maps";
  fs::create_directories(maps);
  const ToolRun c = run("classify -m " + model_ + " --json --label-map " + maps.string() + " " +
                        (dir_ / "test").string());
  ASSERT_EQ(c.code, 0) << c.out;
  const auto [n, ok] = tallyClassify(c.out);
  EXPECT_EQ(n, 16);
  EXPECT_GE(ok, 14) << c.out;  // 4 gray classes, test seeds from 9000
  EXPECT_TRUE(fs::exists(maps / "0.labels.png"));
  const ToolRun e = run("eval -m " + model_ + " " + (dir_ / "test").string());
  EXPECT_EQ(e.code, 0) << e.out;
  EXPECT_NE(e.out.find("textonboost model"), std::string::npos) << e.out;
  EXPECT_EQ(run("classify -m " + model_ + " --method texton " + (dir_ / "test").string()).code, 2);
  EXPECT_EQ(run("classify -m " + model_ + " --distance chi2 " + (dir_ / "test").string()).code, 2);
  const ToolRun r =
      run("eval " + (dir_ / "train").string() + " --method textonboost --repeats 1" + small);
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("method textonboost"), std::string::npos) << r.out;
}

TEST_F(TextonTool, BadInputsAreNamedAndTheRestProcessed) {
  ASSERT_EQ(
      run("train " + (dir_ / "train").string() + " -o " + model_ + " --samples 100 --textons 8")
          .code,
      0);
  const fs::path bad = dir_ / "test" / "stripes0_p6" / "broken.png";
  std::ofstream(bad) << "not a png";
  const ToolRun c = run("classify -m " + model_ + " " + (dir_ / "test").string());
  EXPECT_EQ(c.code, 1);
  EXPECT_NE(c.out.find("broken.png: not a PNG or JPEG"), std::string::npos) << c.out;
  EXPECT_NE(c.out.find("3.png:"), std::string::npos);  // the good files still classified

  fs::create_directories(dir_ / "train" / "empty_class");
  const ToolRun t = run("train " + (dir_ / "train").string() + " -o " +
                        (dir_ / "m2.json").string() + " --samples 100 --textons 8");
  EXPECT_EQ(t.code, 1);
  EXPECT_NE(t.out.find("empty_class: class folder has no PNG/JPEG image"), std::string::npos)
      << t.out;

  std::ofstream(dir_ / "trunc.json") << "{\"format\": \"pcl_terrain_texton_model\", \"vers";
  const ToolRun m = run("classify -m " + (dir_ / "trunc.json").string() + " " + bad.string());
  EXPECT_EQ(m.code, 1);
  EXPECT_NE(m.out.find("trunc.json: truncated or corrupt"), std::string::npos) << m.out;
}

TEST_F(TextonTool, UsageErrorsExitTwoAndHelpExitsZero) {
  EXPECT_EQ(run("").code, 2);
  EXPECT_EQ(run("classify").code, 2);
  EXPECT_EQ(run("eval " + (dir_ / "test").string() + " --split thirds").code, 2);
  EXPECT_EQ(run("eval " + (dir_ / "test").string() + " --group paved").code,
            2);  // not NAME=CLASS,...
  EXPECT_EQ(run("eval " + (dir_ / "test").string() + " --classifier nn --vlad on").code,
            2);  // VLAD needs the SVM
  EXPECT_EQ(run("train " + (dir_ / "train").string() + " -o x.json --bank gabor").code, 2);
  const ToolRun h = run("train --help");
  EXPECT_EQ(h.code, 0);
  for (const char* opt :
       {"--bank", "--bins", "--distance", "--fusion", "--weber", "--views", "--tile", "--preset",
        "--colour", "--classifier", "--vlad", "--scales", "--patch", "--svm-c"})
    EXPECT_NE(h.out.find(opt), std::string::npos) << opt;
  const ToolRun e = run("eval --help");
  for (const char* opt : {"--split", "--repeats", "--split-seed", "--train-per-class", "--method",
                          "--group", "--tb-rounds"})
    EXPECT_NE(e.out.find(opt), std::string::npos) << opt;
}

// The default evaluation never puts one photo on both sides; the seed's half split is still
// there, on request, with a warning in its output.
TEST_F(TextonTool, EvalIsPhotoDisjointByDefaultAndHalfSplitWarns) {
  const std::string d =
      (dir_ / "train").string() + " --samples 100 --textons 16 --colour-textons 4";
  const ToolRun r =
      run("eval " + d +
          " --repeats 2 --json --group stripes=stripes0_p6,stripes60_p6,stripes0_p12,stripes90_p4");
  ASSERT_EQ(r.code, 0) << r.out;
  nlohmann::json j;
  std::istringstream lines(r.out);
  for (std::string line; std::getline(lines, line);)
    if (!line.empty() && line[0] == '{') j = nlohmann::json::parse(line);
  ASSERT_TRUE(j.is_object()) << r.out;
  EXPECT_EQ(j.at("splits").get<int>(), 2);
  EXPECT_EQ(j.at("classifications").get<int>(), 2 * 8);  // 4 classes x 2 test photos x 2 splits
  EXPECT_FALSE(j.contains("warning"));
  EXPECT_TRUE(j.contains("group_rate"));
  EXPECT_GE(j.at("rate").get<double>(), 0.75) << r.out;
  const ToolRun h = run("eval " + d + " --split half");
  EXPECT_EQ(h.code, 0) << h.out;
  EXPECT_NE(h.out.find("warning: --split half"), std::string::npos) << h.out;
  EXPECT_NE(h.out.find("SAME PHOTOS"), std::string::npos);
  const ToolRun l = run("eval " + (dir_ / "train").string() + " --method lbp --repeats 1");
  EXPECT_EQ(l.code, 0) << l.out;
  EXPECT_NE(l.out.find("method lbp"), std::string::npos);
}

// Files are written through a temporary and a rename; a missing directory is a failure (exit
// 1) that names the file, found before any work is done.
TEST_F(TextonTool, OutputsIntoMissingDirectoriesFailWithExitOne) {
  const std::string missing = (dir_ / "no_such_dir" / "x.csv").string();
  const ToolRun e = run("eval " + (dir_ / "train").string() + " --repeats 1 --csv " + missing);
  EXPECT_EQ(e.code, 1);
  EXPECT_NE(e.out.find(missing + ": cannot write"), std::string::npos) << e.out;
  const std::string model = (dir_ / "no_such_dir" / "m.json").string();
  const ToolRun t =
      run("train " + (dir_ / "train").string() + " -o " + model + " --samples 100 --textons 8");
  EXPECT_EQ(t.code, 1);
  EXPECT_NE(t.out.find(model), std::string::npos) << t.out;
  EXPECT_NE(t.out.find("does not exist"), std::string::npos) << t.out;
  ASSERT_EQ(
      run("train " + (dir_ / "train").string() + " -o " + model_ + " --samples 100 --textons 8")
          .code,
      0);
  for (const auto& f : fs::directory_iterator(dir_))
    EXPECT_EQ(f.path().string().find(".tmp"), std::string::npos)
        << "temporary left behind: " << f.path();
}

TEST_F(TextonTool, ViewsAreGroupedInTrainAndClassify) {
  const auto classes = test::textureClasses();
  const fs::path vd = dir_ / "views";
  for (std::size_t c = 0; c < 3; ++c) {
    fs::create_directories(vd / "train" / classes[c].name);
    fs::create_directories(vd / "test" / classes[c].name);
    for (int s = 0; s < 2; ++s)
      for (int v = 0; v < 2; ++v) {
        const std::string f = "s" + std::to_string(s) + "_" + std::to_string(v) + ".png";
        writeGray(vd / "train" / classes[c].name / f,
                  classes[c].make(48, 500 + 100 * c + 10 * s + v));
        writeGray(vd / "test" / classes[c].name / f,
                  classes[c].make(48, 7000 + 100 * c + 10 * s + v));
      }
  }
  const std::string m = (vd / "m.json").string();
  ASSERT_EQ(
      run("train " + (vd / "train").string() + " --views -o " + m + " --samples 200 --textons 16")
          .code,
      0);
  const ToolRun c = run("classify -m " + m + " --json " + (vd / "test").string());
  ASSERT_EQ(c.code, 0) << c.out;
  std::istringstream lines(c.out);
  int n = 0, ok = 0;
  for (std::string line; std::getline(lines, line);) {
    const auto j = nlohmann::json::parse(line);
    EXPECT_EQ(j.at("views").get<int>(), 2);
    const std::string truth =
        fs::path(j.at("sample").get<std::string>()).parent_path().filename().string();
    ok += j.at("label") == truth;
    ++n;
  }
  EXPECT_EQ(n, 6);  // 3 classes x 2 samples, each of 2 views
  EXPECT_GE(ok, 6) << c.out;
}

// The shared tool shell (apps/common/tool_shell.h): each subcommand's records carry their schema,
// a failed photo is {"schema", "file", "status": "error", "error"} and the batch goes on, -q drops
// the timing lines, --version prints the project version.
TEST_F(TextonTool, RecordsCarryTheirSchemaAndFailuresShareOneShape) {
  const ToolRun t = run("train " + (dir_ / "train").string() + " -o " + model_ +
                        " --samples 100 --textons 8 --json");
  ASSERT_EQ(t.code, 0) << t.out;
  const auto tj = nlohmann::json::parse(t.out);
  EXPECT_EQ(tj.at("schema"), "texton-train/1");
  EXPECT_EQ(tj.at("model"), model_);
  EXPECT_EQ(tj.at("files").get<int>(), 16);
  EXPECT_GT(tj.at("textons").get<int>(), 0) << t.out;
  const fs::path bad = dir_ / "test" / "stripes0_p6" / "broken.png";
  std::ofstream(bad) << "not a png";
  const ToolRun c = run("classify -m " + model_ + " --json " + (dir_ / "test").string() + " " +
                        (dir_ / "nothing.png").string());
  EXPECT_EQ(c.code, 1) << c.out;
  std::istringstream lines(c.out);
  int good = 0;
  std::vector<std::string> failed;
  for (std::string line; std::getline(lines, line);) {
    const auto j = nlohmann::json::parse(line);
    EXPECT_EQ(j.at("schema"), "texton-classify/1") << line;
    if (j.value("status", "") == "error") {
      EXPECT_FALSE(j.at("error").get<std::string>().empty()) << line;
      failed.push_back(fs::path(j.at("file").get<std::string>()).filename().string());
    } else {
      ++good;
    }
  }
  EXPECT_EQ(good, 16);
  EXPECT_EQ(failed, (std::vector<std::string>{"nothing.png", "broken.png"}));
  const ToolRun e =
      run("eval " + (dir_ / "train").string() + " --repeats 1 --samples 100 --textons 8 --json -q");
  EXPECT_EQ(e.code, 0) << e.out;
  EXPECT_EQ(e.out.find("[done"), std::string::npos) << e.out;
  EXPECT_EQ(nlohmann::json::parse(e.out).at("schema"), "texton-eval/1");
  EXPECT_EQ(run("eval " + (dir_ / "train").string() + " --sweep --json").code, 2);
  const ToolRun v = run("--version");
  EXPECT_EQ(v.code, 0);
  EXPECT_EQ(v.out.rfind("pcl_terrain_texton ", 0), 0u) << v.out;
}

}  // namespace
