// pcl_terrain_stepfield end to end on simulated SR-3000 frames of a stepfield: JSON records, the
// blocks the library gives on the same cloud, --png pictures, the robot input frame, bad inputs.
#include "tool_runner.h"

#include <pcl_terrain/common/angles.h>
#include <pcl_terrain/sim/scene_library.h>
#include <pcl_terrain/sim/simulator.h>
#include <pcl_terrain/stepfield/block_terrain_extractor.h>

#include <pcl/common/io.h>
#include <pcl/io/pcd_io.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>

using namespace pcl_terrain;
using namespace pcl_terrain::test;
namespace fs = std::filesystem;

namespace {

const std::string kStepfieldTool = toolPath("pcl_terrain_stepfield");

// The map samples' mount: 0.75 m up, 40 deg down.
SensorMount stepfieldMount() {
  SensorMount m;
  m.height = 0.75;
  m.pitch = deg2rad(40.0);
  return m;
}

// One frame of the simulator's stepfield scene (grid at 18 deg), in the sensor or the robot frame.
pcl::PointCloud<pcl::PointXYZ>::Ptr stepfieldFrame(bool robot_frame) {
  const sim::Scene scene =
      sim::makeScene("stepfield", {{"grid_angle", "18"}, {"distance", "0.3"}}, 21);
  const sim::Snapshot snap =
      sim::Simulator(sim::makeSensor("sr3000")).render(scene, stepfieldMount(), {}, 22);
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  pcl::copyPointCloud(robot_frame ? snap.robot_cloud : snap.sensor_cloud, *cloud);
  return cloud;
}

const std::vector<std::string> kMountArgs{"--sensor-height", "0.75", "--sensor-pitch", "40"};

class StepfieldTool : public TempDirTest {
 protected:
  void SetUp() override {
    TempDirTest::SetUp();
    pcl::io::savePCDFileBinary(path("sensor.pcd"), *stepfieldFrame(false));
  }
};

TEST_F(StepfieldTool, JsonRecordHasTheLibrarysBlocks) {
  const ToolRun r = runTool(kStepfieldTool, concat(kMountArgs, {path("sensor.pcd"), "--json"}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto lines = r.jsonLines();
  ASSERT_EQ(lines.size(), 1u) << r.out;
  const nlohmann::json& j = lines[0];
  EXPECT_EQ(j["schema"], "stepfield/1");
  EXPECT_EQ(j["status"], "ok") << r.out;
  ASSERT_FALSE(j["grids"].empty());
  EXPECT_NEAR(j["grids"][0]["theta_deg"].get<double>(), 18.0, 1.5);
  // The library on the same cloud with the same mount: the tool adds nothing and drops nothing.
  BlockExtractionSettings s;
  s.mount = stepfieldMount();
  const BlockExtraction ex = BlockTerrainExtractor(s).extract(stepfieldFrame(false));
  ASSERT_TRUE(ex.found()) << ex.reason;
  EXPECT_EQ(j["blocks"].size(), ex.blocks.size());
  EXPECT_GT(ex.blocks.size(), 10u);
}

TEST_F(StepfieldTool, RobotFrameInputGivesTheSameBlocksWithoutTheMount) {
  pcl::io::savePCDFileBinary(path("robot.pcd"), *stepfieldFrame(true));
  const ToolRun sensor = runTool(
      kStepfieldTool, concat(kMountArgs, {path("sensor.pcd"), "--json", "--no-preprocess"}));
  const ToolRun robot =
      runTool(kStepfieldTool, {path("robot.pcd"), "--json", "--input-frame", "robot"});
  ASSERT_EQ(sensor.exit_code, 0) << sensor.err;
  ASSERT_EQ(robot.exit_code, 0) << robot.err;
  const nlohmann::json a = sensor.jsonLines().at(0), b = robot.jsonLines().at(0);
  ASSERT_EQ(a["blocks"].size(), b["blocks"].size());
  for (std::size_t i = 0; i < a["blocks"].size(); ++i)
    EXPECT_NEAR(a["blocks"][i]["height_m"].get<double>(), b["blocks"][i]["height_m"].get<double>(),
                1e-3)
        << i;
}

#ifdef PCL_TERRAIN_STEPFIELD_PNG
TEST_F(StepfieldTool, PngWritesTheFourPictures) {
  const ToolRun help = runTool(kStepfieldTool, {"--help"});
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("--png"), std::string::npos);
  const ToolRun r = runTool(
      kStepfieldTool, concat(kMountArgs, {path("sensor.pcd"), "--json", "--png", path("png")}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = r.jsonLines().at(0);
  EXPECT_EQ(j["status"], "ok");
  ASSERT_EQ(j["outputs"].size(), 4u);
  std::size_t k = 0;
  for (const char* view : {"heightfield", "edges", "accumulator", "blocks"}) {
    const fs::path png = fs::path(path("png")) / (std::string("sensor.") + view + ".png");
    EXPECT_EQ(j["outputs"][k++], png.string()) << "outputs names the pictures in view order";
    EXPECT_TRUE(fs::exists(png)) << png;
    EXPECT_GT(fs::file_size(png), 1000u) << png;
    EXPECT_TRUE(j["png_ms"].contains(view)) << view;
  }
  for (const auto& e : fs::directory_iterator(path("png")))
    EXPECT_NE(e.path().filename().string()[0], '.') << "temporary left behind: " << e.path();
}

TEST_F(StepfieldTool, PngIntoAFileIsAnErrorNamingTheInput) {
  std::ofstream(path("not_a_dir")) << "x";
  const ToolRun r =
      runTool(kStepfieldTool, concat(kMountArgs, {path("sensor.pcd"), "--png", path("not_a_dir")}));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("sensor.pcd"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--png"), std::string::npos) << r.err;
}

TEST_F(StepfieldTool, PngLeavesAWellFormedEmptyResultAlone) {
  // No finite point: status insufficient_data and exit 0 as without --png, and no picture to draw.
  pcl::PointCloud<pcl::PointXYZ> nan(4, 1);
  for (auto& p : nan) p.x = p.y = p.z = std::numeric_limits<float>::quiet_NaN();
  nan.is_dense = false;
  pcl::io::savePCDFileBinary(path("nan.pcd"), nan);
  const ToolRun r = runTool(kStepfieldTool, {path("nan.pcd"), "--json", "--png", path("png")});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = r.jsonLines().at(0);
  EXPECT_EQ(j["status"], "insufficient_data") << r.out;
  EXPECT_EQ(j["error"], "insufficient data: no finite point (all 4 are no-returns)") << r.out;
  EXPECT_FALSE(j.contains("png")) << r.out;
}
#endif

TEST_F(StepfieldTool, RepeatedNamesGetTheirOwnPictures) {
  fs::create_directories(path("a"));
  fs::create_directories(path("b"));
  fs::copy_file(path("sensor.pcd"), path("a/f.pcd"));
  fs::copy_file(path("sensor.pcd"), path("b/f.pcd"));
  const ToolRun r = runTool(kStepfieldTool, concat(kMountArgs, {path("a/f.pcd"), path("b/f.pcd"),
                                                                "--json", "--png", path("png")}));
#ifdef PCL_TERRAIN_STEPFIELD_PNG
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(fs::path(path("png")) / "f.blocks.png"));
  EXPECT_TRUE(fs::exists(fs::path(path("png")) / "f_2.blocks.png"));
#else
  EXPECT_EQ(r.exit_code, 2) << r.err;  // --png needs the viz module
#endif
}

}  // namespace
