// The pcl_terrain_render tool end to end: exit codes, one line per bad file, atomic outputs,
// the no-display message, on a simulated floor.
#include "tool_runner.h"

#include <pcl_terrain/sim/scene_library.h>
#include <pcl_terrain/sim/simulator.h>

#include <pcl/common/io.h>
#include <pcl/io/pcd_io.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

const std::string kRenderTool = pcl_terrain::test::toolPath("pcl_terrain_render");

// env: "-DISPLAY" removes DISPLAY, "DISPLAY=:7777" sets it.
pcl_terrain::test::ToolRun runRender(const std::string& args, const std::string& env = "") {
  pcl_terrain::test::RunOptions o;
  if (env == "-DISPLAY")
    o.unset_env.push_back("DISPLAY");
  else if (!env.empty())
    o.set_env.push_back(env);
  return pcl_terrain::test::runTool(kRenderTool, pcl_terrain::test::words(args), o);
}

class RenderTool : public pcl_terrain::test::TempDirTest {
 protected:
  void SetUp() override {
    TempDirTest::SetUp();
    root_ = dir_;
    // The simulator's SR-3000 over a floor, 0.5 m up and level: the tool's default mount is right.
    const pcl_terrain::sim::Snapshot snap =
        pcl_terrain::sim::Simulator(pcl_terrain::sim::makeSensor("sr3000"))
            .render(pcl_terrain::sim::makeScene("lab_floor", {{"background", "0"}}, 1),
                    pcl_terrain::SensorMount(), {}, 2);
    pcl::PointCloud<pcl::PointXYZ> cloud;
    pcl::copyPointCloud(snap.sensor_cloud, cloud);
    pcl::io::savePCDFileBinary(path("floor.pcd"), cloud);
    pcl_terrain::test::writeBytes(path("junk.pcd"), "not a point cloud\n");
  }
  fs::path root_;  ///< dir_ as a path
};

TEST_F(RenderTool, HelpListsEveryOption) {
  const pcl_terrain::test::ToolRun r = runRender("--help");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* o : {"--all",
                        "--histogram",
                        "--volume",
                        "--sorted",
                        "--cloud",
                        "--export-vti",
                        "--export-csv",
                        "--classify",
                        "--size",
                        "--preset",
                        "--angle-resolution",
                        "--rho-x-range",
                        "--rho-y-range",
                        "--d-min",
                        "--d-max",
                        "--d-resolution",
                        "--tm",
                        "--th",
                        "--tn",
                        "--tp",
                        "--max-step",
                        "--max-incline",
                        "--sensor-height",
                        "--sensor-pitch",
                        "--sensor-roll",
                        "--json",
                        "xvfb-run -a"})
    EXPECT_NE(r.out.find(o), std::string::npos) << o;
}

TEST_F(RenderTool, UsageErrorsExitTwo) {
  EXPECT_EQ(runRender(path("floor.pcd") + " --histogram").exit_code, 2) << "no -o";
  EXPECT_EQ(runRender(path("floor.pcd") + " -o " + path("out")).exit_code, 2) << "nothing to write";
  const pcl_terrain::test::ToolRun r =
      runRender(path("floor.pcd") + " --histogram --size 12x5 -o " + path("out"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--size"), std::string::npos) << r.err;
  EXPECT_EQ(runRender(path("floor.pcd") + " --histogram --tm 3 -o " + path("out")).exit_code, 2);
  EXPECT_EQ(
      runRender(path("floor.pcd") + " --histogram --rho-x-range 5 -o " + path("out")).exit_code, 2);
}

TEST_F(RenderTool, BadFileIsNamedOnceTheRestContinue) {
  const pcl_terrain::test::ToolRun r = runRender(path("junk.pcd") + " " + path("floor.pcd") +
                                                     " --histogram --sorted --cloud --export-csv "
                                                     "--export-vti --classify --size 800x500 -o " +
                                                     path("out"),
                                                 "-DISPLAY");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find("junk.pcd"), std::string::npos) << r.err;
  for (const char* f : {"floor_histogram.png", "floor_sorted.png", "floor_cloud.png",
                        "floor_hough.csv", "floor_hough.vti"})
    EXPECT_TRUE(fs::exists(root_ / "out" / f)) << f;
  // The PNG's size from its IHDR chunk (bytes 16-23, big-endian), read without any PNG library.
  const std::string png = pcl_terrain::test::readBytes(path("out/floor_histogram.png"));
  ASSERT_GE(png.size(), 24u);
  ASSERT_EQ(png.substr(1, 3), "PNG");
  const auto be32 = [&](std::size_t at) {
    std::uint32_t v = 0;
    for (std::size_t k = 0; k < 4; ++k) v = (v << 8) | static_cast<unsigned char>(png[at + k]);
    return v;
  };
  EXPECT_EQ(be32(16), 800u);
  EXPECT_EQ(be32(20), 500u);
  // Nothing half-written stays: no temp files in the output directory.
  for (const auto& e : fs::directory_iterator(root_ / "out"))
    EXPECT_NE(e.path().filename().string().front(), '.') << e.path();
}

TEST_F(RenderTool, JsonLinesOnePerInputFailedOnesToo) {
  const pcl_terrain::test::ToolRun r =
      runRender(path("junk.pcd") + " " + path("floor.pcd") +
                    " --histogram --export-csv --json -o " + path("out"),
                "-DISPLAY");
  EXPECT_EQ(r.exit_code, 1);
  ASSERT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 2) << r.out;
  const std::string first = r.out.substr(0, r.out.find('\n')),
                    second = r.out.substr(r.out.find('\n') + 1);
  const nlohmann::json failed = nlohmann::json::parse(first), ok = nlohmann::json::parse(second);
  // The one failure shape of every tool: schema, file, status "error", error.
  EXPECT_EQ(failed["schema"], "render/1") << first;
  EXPECT_EQ(failed["status"], "error") << first;
  EXPECT_NE(failed["file"].get<std::string>().find("junk.pcd"), std::string::npos) << first;
  EXPECT_NE(failed["error"].get<std::string>().find("not a PCD file"), std::string::npos) << first;
  EXPECT_EQ(ok["status"], "ok") << second;
  EXPECT_EQ(ok["class"], "floor") << second;
  // "outputs": every tool's name for the files an input wrote.
  ASSERT_TRUE(ok["outputs"].is_array()) << second;
  std::vector<std::string> names;
  for (const auto& f : ok["outputs"]) names.push_back(fs::path(f.get<std::string>()).filename());
  EXPECT_EQ(names, (std::vector<std::string>{"floor_histogram.png", "floor_hough.csv"})) << second;
}

TEST_F(RenderTool, VolumeWithoutDisplaySaysSoAndExitsTwo) {
  pcl_terrain::test::ToolRun r =
      runRender(path("floor.pcd") + " --volume -o " + path("out"), "-DISPLAY");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no X display: run under xvfb-run -a"), std::string::npos) << r.err;
  // With other views the display-free ones are still written.
  r = runRender(path("floor.pcd") + " --all -o " + path("out"), "-DISPLAY");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(fs::exists(root_ / "out" / "floor_histogram.png"));
  EXPECT_FALSE(fs::exists(root_ / "out" / "floor_volume.png"));
  // A DISPLAY that no server answers is the same message, not a crash.
  r = runRender(path("floor.pcd") + " --volume -o " + path("out"), "DISPLAY=:7777");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no X display"), std::string::npos) << r.err;
}

TEST_F(RenderTool, AllViewsWithADisplay) {
  if (!std::getenv("DISPLAY")) GTEST_SKIP() << "needs OpenGL: run under xvfb-run -a";
  const pcl_terrain::test::ToolRun r =
      runRender(path("floor.pcd") + " --all --classify --size 640x480 -o " + path("out"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f :
       {"floor_histogram.png", "floor_volume.png", "floor_sorted.png", "floor_cloud.png"})
    EXPECT_TRUE(fs::exists(root_ / "out" / f)) << f;
  EXPECT_NE(r.out.find("floor"), std::string::npos) << r.out;
}

}  // namespace
