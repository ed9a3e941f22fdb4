// The stepfield/1 record (stepfield_record.h): what an extraction writes, how an error stops it,
// and each block's nearest level.
#include <pcl_terrain/common/angles.h>
#include <pcl_terrain/stepfield/stepfield_record.h>

#include <gtest/gtest.h>

namespace pcl_terrain {
namespace {

BlockExtraction oneGridTwoBlocks() {
  BlockExtraction ex;
  ex.status = Status::Ok;
  GridHypothesis g;
  g.pose.theta = deg2rad(18.0);
  g.pose.offset_x = 0.012;
  g.pose.offset_y = -0.03;
  g.pose.cell = 0.09;
  g.support = 321;
  g.region_cells = 77;
  ex.grids.push_back(g);
  Block low, high;
  low.centre = {1.0, -0.5};
  low.height = 0.07;  // nearer 0.05 than 0.1
  low.a = 3;
  low.b = -2;
  high.centre = {1.2, 0.25};
  high.height = 0.26;  // nearer 0.3 than 0.2
  high.support = 90;
  high.spread = 0.004;
  ex.blocks = {low, high};
  return ex;
}

TEST(StepfieldRecord, WritesEveryGridAndBlockWithItsNearestLevel) {
  const nlohmann::json j =
      toStepfieldRecord("f.pcd", oneGridTwoBlocks(), HeightLevels(), {25344, true, 8.5});
  EXPECT_EQ(j["schema"], "stepfield/1");
  EXPECT_EQ(j["file"], "f.pcd");
  EXPECT_EQ(j["status"], "ok");
  EXPECT_FALSE(j.contains("error"));
  EXPECT_EQ(j["points"], 25344);
  EXPECT_EQ(j["organised"], true);
  EXPECT_DOUBLE_EQ(j["time_ms"].get<double>(), 8.5);
  ASSERT_EQ(j["grids"].size(), 1u);
  EXPECT_NEAR(j["grids"][0]["theta_deg"].get<double>(), 18.0, 1e-12);
  EXPECT_DOUBLE_EQ(j["grids"][0]["offset_y_m"].get<double>(), -0.03);
  EXPECT_EQ(j["grids"][0]["support"], 321);
  EXPECT_EQ(j["grids"][0]["region_cells"], 77);
  ASSERT_EQ(j["blocks"].size(), 2u);
  EXPECT_DOUBLE_EQ(j["blocks"][0]["level_m"].get<double>(), 0.05);
  EXPECT_DOUBLE_EQ(j["blocks"][1]["level_m"].get<double>(), 0.3);
  EXPECT_EQ(j["blocks"][0]["a"], 3);
  EXPECT_EQ(j["blocks"][0]["b"], -2);
  EXPECT_DOUBLE_EQ(j["blocks"][1]["spread_m"].get<double>(), 0.004);
  EXPECT_EQ(j["blocks"][1]["support"], 90);
}

TEST(StepfieldRecord, OtherLevelsChangeOnlyTheLevels) {
  const nlohmann::json j = toStepfieldRecord("f.pcd", oneGridTwoBlocks(), HeightLevels({0.1, 0.2}),
                                             StepfieldFrameInfo{});
  EXPECT_DOUBLE_EQ(j["blocks"][0]["level_m"].get<double>(), 0.1);
  EXPECT_DOUBLE_EQ(j["blocks"][1]["level_m"].get<double>(), 0.2);
  EXPECT_DOUBLE_EQ(j["blocks"][1]["height_m"].get<double>(), 0.26);
}

TEST(StepfieldRecord, AnErrorStopsAfterItsReasonAndNoGridSaysWhy) {
  BlockExtraction failed = oneGridTwoBlocks();
  failed.status = Status::Error;
  failed.reason = "f.pcd: truncated";
  const nlohmann::json e = toStepfieldRecord("f.pcd", failed, HeightLevels(), {10, false, 1.0});
  EXPECT_EQ(e, nlohmann::json({{"schema", "stepfield/1"},
                               {"file", "f.pcd"},
                               {"status", "error"},
                               {"error", "f.pcd: truncated"}}));
  BlockExtraction none;
  none.reason = "no grid found";
  const nlohmann::json n = toStepfieldRecord("g.pcd", none, HeightLevels(), {10, false, 1.0});
  EXPECT_EQ(n["status"], "insufficient_data");
  EXPECT_EQ(n["error"], "no grid found");
  EXPECT_TRUE(n["blocks"].empty());
  EXPECT_EQ(n["points"], 10);
}

}  // namespace
}  // namespace pcl_terrain
