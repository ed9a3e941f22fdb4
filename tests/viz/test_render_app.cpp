// The pcl_terrain_render tool end to end: exit codes, one line per bad file, atomic outputs,
// the no-display message. Runs the built binary (PCL_TERRAIN_RENDER_EXE) through /bin/sh.
#include "viz_test_scenes.h"

#include <pcl_terrain/viz/image_io.h>

#include <pcl/io/pcd_io.h>
#include <vtkImageData.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

struct ToolRun {
  int code = -1;
  std::string out, err;
};

// env is prepended to the command, e.g. "env -u DISPLAY".
ToolRun run(const std::string& args, const std::string& env = "") {
  // Per process: ctest -j runs the cases of this file in parallel processes.
  const fs::path dir = fs::temp_directory_path() / "pcl_terrain_test_render_app" / std::to_string(::getpid());
  fs::create_directories(dir);
  const std::string out = (dir / "stdout").string(), err = (dir / "stderr").string();
  const std::string cmd = env + " " + PCL_TERRAIN_RENDER_EXE + " " + args + " >" + out + " 2>" + err;
  const int status = std::system(cmd.c_str());
  ToolRun r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  const auto slurp = [](const std::string& p) {
    std::ifstream in(p);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

class RenderApp : public ::testing::Test {
 protected:
  void SetUp() override {
    // Per process too: two test runs at once (two builds, or ctest -j) must not share a directory.
    root_ = fs::temp_directory_path() / "pcl_terrain_test_render_app" / std::to_string(::getpid()) /
            ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(root_);
    fs::create_directories(root_);
    // A sensor-frame-equal robot-frame floor (the synthetic scenes are levelled): pitch 0 is right.
    const auto cloud = pcl_terrain::viz::test::sceneCloud("floor");
    pcl::io::savePCDFileBinary((root_ / "floor.pcd").string(), cloud);
    std::ofstream(root_ / "junk.pcd") << "not a point cloud\n";
  }
  void TearDown() override { fs::remove_all(root_); }
  std::string path(const std::string& name) const { return (root_ / name).string(); }
  fs::path root_;
};

TEST_F(RenderApp, HelpListsEveryOption) {
  const ToolRun r = run("--help");
  EXPECT_EQ(r.code, 0);
  for (const char* o : {"--all", "--histogram", "--volume", "--sorted", "--cloud", "--export-vti", "--export-csv",
                        "--classify", "--size", "--preset", "--angle-resolution", "--rho-x-range", "--rho-y-range",
                        "--d-min", "--d-max", "--d-resolution", "--tm", "--th", "--tn", "--tp", "--max-step",
                        "--max-incline", "--sensor-height", "--sensor-pitch", "--sensor-roll", "--json", "xvfb-run -a"})
    EXPECT_NE(r.out.find(o), std::string::npos) << o;
}

TEST_F(RenderApp, UsageErrorsExitTwo) {
  EXPECT_EQ(run(path("floor.pcd") + " --histogram").code, 2) << "no -o";
  EXPECT_EQ(run(path("floor.pcd") + " -o " + path("out")).code, 2) << "nothing to write";
  const ToolRun r = run(path("floor.pcd") + " --histogram --size 12x5 -o " + path("out"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--size"), std::string::npos) << r.err;
  EXPECT_EQ(run(path("floor.pcd") + " --histogram --tm 3 -o " + path("out")).code, 2);
  EXPECT_EQ(run(path("floor.pcd") + " --histogram --rho-x-range 5 -o " + path("out")).code, 2);
}

TEST_F(RenderApp, BadFileIsNamedOnceTheRestContinue) {
  const ToolRun r = run(path("junk.pcd") + " " + path("floor.pcd") + " --histogram --sorted --cloud --export-csv "
                    "--export-vti --classify --size 800x500 -o " + path("out"), "env -u DISPLAY");
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find("junk.pcd"), std::string::npos) << r.err;
  for (const char* f : {"floor_histogram.png", "floor_sorted.png", "floor_cloud.png", "floor_hough.csv", "floor_hough.vti"})
    EXPECT_TRUE(fs::exists(root_ / "out" / f)) << f;
  vtkSmartPointer<vtkImageData> img = pcl_terrain::viz::readPng(path("out/floor_histogram.png"));
  ASSERT_TRUE(img);
  int dims[3];
  img->GetDimensions(dims);
  EXPECT_EQ(dims[0], 800);
  EXPECT_EQ(dims[1], 500);
  // Nothing half-written stays: no temp files in the output directory.
  for (const auto& e : fs::directory_iterator(root_ / "out"))
    EXPECT_NE(e.path().filename().string().front(), '.') << e.path();
}

TEST_F(RenderApp, JsonLinesOnePerInputFailedOnesToo) {
  const ToolRun r = run(path("junk.pcd") + " " + path("floor.pcd") + " --histogram --export-csv --json -o " +
                        path("out"), "env -u DISPLAY");
  EXPECT_EQ(r.code, 1);
  ASSERT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 2) << r.out;
  const std::string first = r.out.substr(0, r.out.find('\n')), second = r.out.substr(r.out.find('\n') + 1);
  const nlohmann::json failed = nlohmann::json::parse(first), ok = nlohmann::json::parse(second);
  // The one failure shape of every tool: schema, file, status "error", error.
  EXPECT_EQ(failed["schema"], "render/1") << first;
  EXPECT_EQ(failed["status"], "error") << first;
  EXPECT_NE(failed["file"].get<std::string>().find("junk.pcd"), std::string::npos) << first;
  EXPECT_NE(failed["error"].get<std::string>().find("not a PCD file"), std::string::npos) << first;
  EXPECT_EQ(ok["status"], "ok") << second;
  EXPECT_EQ(ok["class"], "floor") << second;
  EXPECT_NE(second.find("floor_hough.csv"), std::string::npos) << second;
}

TEST_F(RenderApp, VolumeWithoutDisplaySaysSoAndExitsTwo) {
  ToolRun r = run(path("floor.pcd") + " --volume -o " + path("out"), "env -u DISPLAY");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("no X display: run under xvfb-run -a"), std::string::npos) << r.err;
  // With other views the display-free ones are still written.
  r = run(path("floor.pcd") + " --all -o " + path("out"), "env -u DISPLAY");
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(fs::exists(root_ / "out" / "floor_histogram.png"));
  EXPECT_FALSE(fs::exists(root_ / "out" / "floor_volume.png"));
  // A DISPLAY that no server answers is the same message, not a crash.
  r = run(path("floor.pcd") + " --volume -o " + path("out"), "env DISPLAY=:7777");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("no X display"), std::string::npos) << r.err;
}

TEST_F(RenderApp, AllViewsWithADisplay) {
  if (!std::getenv("DISPLAY")) GTEST_SKIP() << "needs OpenGL: run under xvfb-run -a";
  const ToolRun r = run(path("floor.pcd") + " --all --classify --size 640x480 -o " + path("out"));
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* f : {"floor_histogram.png", "floor_volume.png", "floor_sorted.png", "floor_cloud.png"})
    EXPECT_TRUE(fs::exists(root_ / "out" / f)) << f;
  EXPECT_NE(r.out.find("floor"), std::string::npos) << r.out;
}

}  // namespace
