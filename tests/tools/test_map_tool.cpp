// pcl_terrain_map as a user runs it: the committed drive over a stepfield (samples/map, true poses
// in the sidecars), training the rules from an operator's file, and every kind of bad input.
#include "tool_runner.h"

#include <pcl_terrain/stepfield/map_block_point.h>

#include <pcl/io/impl/pcd_io.hpp>
#include <pcl/io/pcd_io.h>

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

using namespace pcl_terrain::test;
using pcl_terrain::MapBlockPoint;
namespace fs = std::filesystem;
using nlohmann::json;

namespace {
const std::string kMapTool = toolPath("pcl_terrain_map");
constexpr double kCell = 0.09;  // [m] the samples' post width
constexpr double kPi = 3.14159265358979323846;

std::string sourceDir() {
  const char* src = std::getenv("PCL_TERRAIN_SOURCE_DIR");
  return src ? src : ".";
}
std::string mapSamples() {
  return sourceDir() + "/samples/map";
}
std::string mapSample(int i) {
  return mapSamples() + "/frame_0" + std::to_string(i) + ".pcd";
}

// The samples' sensor: 0.75 m up, pitched 40 deg down (samples/map/make_samples.sh).
std::vector<std::string> mapArgs(const std::vector<std::string>& more) {
  return concat({"--json", "--sensor-height", "0.75", "--sensor-pitch", "40"}, more);
}

std::vector<json> jsonLines(const ToolRun& run) {
  std::vector<json> out;
  for (const auto& line : run.outLines())
    if (!line.empty() && line[0] == '{') out.push_back(json::parse(line));
  return out;
}

struct TruePose {
  double x, y, yaw;  // [m, m, rad] robot in the scene
};
TruePose truePose(int i) {
  const json side = json::parse(readBytes(mapSamples() + "/frame_0" + std::to_string(i) + ".json"));
  return {side["pose"]["x_m"], side["pose"]["y_m"],
          side["pose"]["yaw_deg"].get<double>() * kPi / 180.0};
}

}  // namespace

using MapToolTest = TempDirTest;

TEST(MapTool, HelpDocumentsEveryOption) {
  const ToolRun run = runTool(kMapTool, {"--help"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  for (const char* option :
       {"--json", "--rules", "--default-action", "--detectors", "--attitude", "--odometry",
        "--odometry-cost", "--train", "--save-rules", "--print-rules", "--sensor-height",
        "--sensor-pitch", "--max-score", "--min-margin", "--agreement-tolerance", "--match-radius",
        "--min-overlap", "--motion-cost"})
    EXPECT_NE(run.out.find(option), std::string::npos) << option;
}

// The motion the tool estimates between frames is the true motion (from the sidecars) expressed in
// the previous robot frame, within one cell and 2 deg (issue #6's targets).
TEST(MapTool, SampleDriveMotionMatchesTheTruePoses) {
  const ToolRun run = runTool(kMapTool, mapArgs({mapSamples()}));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::vector<json> frames = jsonLines(run);
  ASSERT_EQ(frames.size(), 6u) << run.out;
  EXPECT_EQ(frames[0]["motion"]["status"], "initialised");
  for (int i = 1; i < 6; ++i) {
    const json& f = frames[i];
    SCOPED_TRACE(f.dump());
    EXPECT_EQ(f["file"], mapSample(i));
    ASSERT_EQ(f["motion"]["status"], "merged");
    const TruePose a = truePose(i - 1), b = truePose(i);
    const double c = std::cos(a.yaw), s = std::sin(a.yaw);
    const double dx = c * (b.x - a.x) + s * (b.y - a.y), dy = -s * (b.x - a.x) + c * (b.y - a.y);
    EXPECT_NEAR(f["motion"]["dx"].get<double>(), dx, kCell);
    EXPECT_NEAR(f["motion"]["dy"].get<double>(), dy, kCell);
    EXPECT_NEAR(f["motion"]["dyaw_deg"].get<double>(), (b.yaw - a.yaw) * 180.0 / kPi, 2.0);
    const double quality = f["motion"]["quality"];
    EXPECT_GT(quality, 0.0);
    EXPECT_LE(quality, 1.0);
    EXPECT_GE(f["map_blocks"].get<int>(), frames[i - 1]["map_blocks"].get<int>())
        << "the map only grows";
  }
  // The pose accumulates the motions: after 5 frames within one cell of the truth (no drift).
  const TruePose first = truePose(0), last = truePose(5);
  const double c = std::cos(first.yaw), s = std::sin(first.yaw);
  EXPECT_NEAR(frames[5]["pose"]["x"].get<double>(), c * (last.x - first.x) + s * (last.y - first.y),
              kCell);
  EXPECT_NEAR(frames[5]["pose"]["y"].get<double>(),
              -s * (last.x - first.x) + c * (last.y - first.y), kCell);
  EXPECT_NEAR(frames[5]["pose"]["yaw_deg"].get<double>(), (last.yaw - first.yaw) * 180.0 / kPi,
              2.0);
}

// Every frame's action is what the seed example's rules give for the features it reports.
TEST(MapTool, ActionFollowsTheSeedExampleRules) {
  const ToolRun run = runTool(kMapTool, mapArgs({mapSamples()}));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  for (const json& f : jsonLines(run)) {
    SCOPED_TRACE(f.dump());
    const auto features = f["features"].get<std::vector<std::string>>();
    auto has = [&](const std::string& n) {
      return std::find(features.begin(), features.end(), n) != features.end();
    };
    // rules_seed_example.json: 0 forward; EXCEPT 1 obstacle_front -> left (EXCEPT 2 obstacle_left
    // -> right), IF-NOT 3 hole_front -> reverse.
    std::string action = "go forward";
    std::vector<int> path = {0};
    if (has("obstacle_front")) {
      action = "go left";
      path.push_back(1);
      if (has("obstacle_left")) {
        action = "go right";
        path.push_back(2);
      }
    } else if (has("hole_front")) {
      action = "reverse";
      path.push_back(3);
    }
    EXPECT_EQ(f["action"], action);
    EXPECT_EQ(f["rule_path"].get<std::vector<int>>(), path);
    for (const std::string& n : features) {  // an unobserved area has no blocks to show
      if (n.rfind("unobserved", 0) != 0) {
        EXPECT_FALSE(f["feature_blocks"][n].empty()) << n << " has no blocks";
      }
    }
  }
}

TEST(MapTool, SameOutputOnEveryRun) {
  auto strip = [](std::vector<json> frames) {
    for (json& f : frames) f.erase("time_ms");
    return json(frames).dump();
  };
  const ToolRun a = runTool(kMapTool, mapArgs({mapSamples()}));
  const ToolRun b = runTool(kMapTool, mapArgs({mapSamples()}));
  EXPECT_EQ(strip(jsonLines(a)), strip(jsonLines(b)));
}

TEST(MapTool, ReadableLinesNameMotionFeaturesAndAction) {
  const ToolRun run = runTool(
      kMapTool, {"--sensor-height", "0.75", "--sensor-pitch", "40", mapSample(0), mapSample(1)});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto lines = run.outLines();
  ASSERT_EQ(lines.size(), 2u) << run.out;
  EXPECT_NE(lines[0].find("initialised"), std::string::npos) << lines[0];
  EXPECT_NE(lines[1].find("merged"), std::string::npos) << lines[1];
  EXPECT_NE(lines[1].find("action: go forward [rules 0]"), std::string::npos) << lines[1];
}

// A frame without a stepfield (flat floor) has no blocks: the map keeps its state, the motion is
// unknown, and the rules still give an action; that is not an error.
TEST(MapTool, FrameWithoutBlocksKeepsTheMap) {
  const std::string floor = sourceDir() + "/samples/classify/floor.pcd";
  const ToolRun run = runTool(kMapTool, mapArgs({mapSample(0), floor, mapSample(1)}));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::vector<json> frames = jsonLines(run);
  ASSERT_EQ(frames.size(), 3u);
  EXPECT_EQ(frames[1]["status"], "ok");
  EXPECT_EQ(frames[1]["blocks"], 0);
  EXPECT_EQ(frames[1]["motion"]["status"], "no_blocks");
  EXPECT_TRUE(frames[1]["motion"]["dx"].is_null());
  EXPECT_EQ(frames[1]["map_blocks"], frames[0]["map_blocks"]);
  EXPECT_FALSE(frames[1]["action"].get<std::string>().empty());
  EXPECT_EQ(frames[2]["motion"]["status"], "merged") << frames[2].dump();
}

TEST_F(MapToolTest, UnreadableFrameIsNamedAndTheDriveGoesOn) {
  writeBytes(path("broken.pcd"),
             "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
             "WIDTH 1000\nHEIGHT 1\nPOINTS 1000\nDATA binary\nabc");
  const ToolRun run = runTool(
      kMapTool, mapArgs({mapSample(0), path("broken.pcd"), path("missing.pcd"), mapSample(1)}));
  EXPECT_EQ(run.exit_code, 1);
  // Arguments that name nothing are reported before the drive starts; frames in the order given.
  const std::vector<json> frames = jsonLines(run);
  ASSERT_EQ(frames.size(), 4u) << run.out;
  EXPECT_EQ(frames[0]["file"], path("missing.pcd"));
  EXPECT_EQ(frames[0]["status"], "error");
  EXPECT_NE(frames[0]["error"].get<std::string>().find("no such file"), std::string::npos)
      << frames[0].dump();
  EXPECT_EQ(frames[1]["file"], mapSample(0));
  EXPECT_EQ(frames[2]["file"], path("broken.pcd"));
  EXPECT_EQ(frames[2]["status"], "error");
  EXPECT_FALSE(frames[2]["error"].get<std::string>().empty());
  EXPECT_EQ(frames[3]["motion"]["status"], "merged") << "the map survives bad frames";
}

TEST_F(MapToolTest, RuleFileThatDoesNotParseNamesFileAndLine) {
  writeBytes(path("rules.json"),
             "{\n  \"format\": \"pcl_terrain.rdr\",\n  \"rules\": [ oops ]\n}\n");
  const ToolRun run = runTool(kMapTool, mapArgs({"--rules", path("rules.json"), mapSample(0)}));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_TRUE(run.out.empty()) << "no frame is run with a broken rule file";
  EXPECT_NE(run.err.find(path("rules.json")), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("line 3"), std::string::npos) << run.err;
}

TEST_F(MapToolTest, RuleNamingAnUnknownFeatureIsRefused) {
  std::string rules = readBytes(sourceDir() + "/pcl_terrain/driving/data/rules_seed_example.json");
  const std::size_t at = rules.find("\"obstacle_left\",");
  ASSERT_NE(at, std::string::npos);
  rules.replace(at, std::string("\"obstacle_left\",").size(), "\"flying_saucer\",");
  writeBytes(path("rules.json"), rules);
  const ToolRun run = runTool(kMapTool, mapArgs({"--rules", path("rules.json"), mapSample(0)}));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("flying_saucer"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("rule 2"), std::string::npos) << run.err;
}

TEST_F(MapToolTest, DetectorFileErrorsNameTheDetector) {
  writeBytes(
      path("detectors.json"),
      R"({"format": "pcl_terrain.detectors", "version": 1, "detectors": [)"
      R"({"name": "wobble", "pattern": "spiral", "region": {"forward": [0, 2], "left": [-1, 1]}}]})");
  const ToolRun run =
      runTool(kMapTool, mapArgs({"--detectors", path("detectors.json"), mapSample(0)}));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("wobble"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("spiral"), std::string::npos) << run.err;
}

TEST_F(MapToolTest, BadOptionsAreUsageErrors) {
  EXPECT_EQ(runTool(kMapTool, mapArgs({"--motion-cost", "0.01", mapSample(0)})).exit_code, 2);
  EXPECT_EQ(runTool(kMapTool, mapArgs({"--min-overlap", "0", mapSample(0)})).exit_code, 2);
  EXPECT_EQ(runTool(kMapTool, mapArgs({"--max-score", "-0.1", mapSample(0)})).exit_code, 2);
  const ToolRun empty_action = runTool(kMapTool, mapArgs({"--default-action", "", mapSample(0)}));
  EXPECT_EQ(empty_action.exit_code, 2);
  EXPECT_NE(empty_action.err.find("--default-action"), std::string::npos) << empty_action.err;
  EXPECT_EQ(runTool(kMapTool, mapArgs({"--sensor-height", "-1", mapSample(0)})).exit_code, 2);
  const ToolRun run = runTool(kMapTool, mapArgs({"--train", path("t.jsonl"), mapSample(0)}));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("--save-rules"), std::string::npos) << run.err;
}

// The operator says "reverse" where the rules say "go left": the new rule goes where evaluation
// stopped (rule 1 fired, its EXCEPT child 2 did not: rule 2's IF-NOT branch), is checked against
// the cornerstone of rule 1 (the rule whose conclusion it corrects) and saved; the saved rules then
// give "reverse" for that frame. Frame 2 is run after frames 0 and 1: the obstacle in front is at
// the robot's feet, seen only in the map (frame 2 alone does not see it).
TEST_F(MapToolTest, TrainingGrowsTheRulesAndSavesThem) {
  const ToolRun before = runTool(kMapTool, mapArgs({mapSample(0), mapSample(1), mapSample(2)}));
  ASSERT_EQ(before.exit_code, 0) << before.err;
  const json frame = jsonLines(before).at(2);
  ASSERT_EQ(frame["action"], "go left") << frame.dump();
  const auto features = frame["features"].get<std::vector<std::string>>();
  ASSERT_NE(std::find(features.begin(), features.end(), "step_up_front"), features.end())
      << frame.dump();

  writeBytes(path("train.jsonl"),
             "# operator corrections\n"
             "{\"file\": \"frame_02.pcd\", \"action\": \"reverse\", \"conditions\": "
             "[\"step_up_front\"]}\n");
  const ToolRun run =
      runTool(kMapTool, mapArgs({"--train", path("train.jsonl"), "--save-rules", path("grown.json"),
                                 mapSample(0), mapSample(1), mapSample(2)}));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const json trained = jsonLines(run).at(2);
  SCOPED_TRACE(trained.dump());
  EXPECT_EQ(trained["training"]["corrected"], true);
  EXPECT_EQ(trained["training"]["rule_added"], 4);
  EXPECT_EQ(trained["training"]["attached_to"], 2);
  EXPECT_EQ(trained["training"]["branch"], "if_not");
  EXPECT_EQ(trained["training"]["checked_against"], 1);
  ASSERT_TRUE(fs::exists(path("grown.json")));
  for (const auto& e : fs::directory_iterator(dir_))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos)
        << "temporary file left: " << e.path();

  const ToolRun after = runTool(
      kMapTool, mapArgs({"--rules", path("grown.json"), mapSample(0), mapSample(1), mapSample(2)}));
  ASSERT_EQ(after.exit_code, 0) << after.err;
  const json again = jsonLines(after).at(2);
  EXPECT_EQ(again["action"], "reverse");
  EXPECT_EQ(again["rule_path"].get<std::vector<int>>(), (std::vector<int>{0, 1, 4}));
}

// A correction whose condition also holds for the cornerstone of the rule it corrects is refused,
// naming the condition; the rules file is still written, without that rule.
TEST_F(MapToolTest, CorrectionContradictingTheCornerstoneIsRefused) {
  // Rule 1's cornerstone has obstacle_front present, so "obstacle_front" cannot tell them apart.
  writeBytes(path("train.jsonl"),
             "{\"file\": \"frame_02.pcd\", \"action\": \"reverse\", \"conditions\": "
             "[\"obstacle_front\"]}\n");
  const ToolRun run =
      runTool(kMapTool, mapArgs({"--train", path("train.jsonl"), "--save-rules", path("grown.json"),
                                 mapSample(0), mapSample(1), mapSample(2)}));
  EXPECT_EQ(run.exit_code, 1);
  const json f = jsonLines(run).at(2);
  SCOPED_TRACE(f.dump());
  EXPECT_EQ(f["action"], "go left");
  ASSERT_TRUE(f["training"].contains("error"));
  const std::string error = f["training"]["error"];
  EXPECT_NE(error.find("line 1"), std::string::npos);
  EXPECT_NE(error.find("obstacle_front"), std::string::npos);
  EXPECT_NE(error.find("cornerstone"), std::string::npos);
  const ToolRun after = runTool(
      kMapTool, mapArgs({"--rules", path("grown.json"), mapSample(0), mapSample(1), mapSample(2)}));
  EXPECT_EQ(jsonLines(after).at(2)["action"], "go left");
}

TEST_F(MapToolTest, RulesAreNotHalfWrittenWhenSavingFails) {
  writeBytes(path("train.jsonl"),
             "{\"file\": \"frame_02.pcd\", \"action\": \"reverse\", \"conditions\": "
             "[\"step_up_front\"]}\n");
  fs::create_directory(path("rules_dir.json"));  // the target is a directory: rename must fail
  const ToolRun run = runTool(
      kMapTool, mapArgs({"--train", path("train.jsonl"), "--save-rules", path("rules_dir.json"),
                         mapSample(0), mapSample(1), mapSample(2)}));
  // Issue 30: refused before any frame and the training run, so no trained rules are lost.
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_TRUE(run.out.empty()) << run.out;
  EXPECT_NE(run.err.find("rules_dir.json: output path is a directory"), std::string::npos)
      << run.err;
  EXPECT_TRUE(fs::is_directory(path("rules_dir.json")));
  std::size_t entries = 0;
  for (const auto& e : fs::directory_iterator(dir_)) {
    (void)e;
    ++entries;
  }
  EXPECT_EQ(entries, 2u) << "only train.jsonl and the directory: no temporary file left";
}

TEST_F(MapToolTest, TrainFileErrorsNameTheLine) {
  writeBytes(path("train.jsonl"),
             "{\"file\": \"frame_02.pcd\", \"action\": \"reverse\"}\nnot json\n");
  const ToolRun run = runTool(kMapTool, mapArgs({"--train", path("train.jsonl"), "--save-rules",
                                                 path("grown.json"), mapSample(2)}));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find(path("train.jsonl") + ":2"), std::string::npos) << run.err;
  EXPECT_FALSE(fs::exists(path("grown.json")));
}

// Attitude is given to the rules as numbers: a rule on pitch_deg fires only for the frame whose
// attitude says the robot is pitched.
TEST_F(MapToolTest, AttitudeReachesTheRules) {
  writeBytes(path("attitude.jsonl"),
             "{\"file\": \"frame_01.pcd\", \"roll_deg\": 0, \"pitch_deg\": 25}\n");
  writeBytes(
      path("train.jsonl"),
      "{\"file\": \"frame_01.pcd\", \"action\": \"stop\", \"conditions\": [\"pitch_deg > 20\"]}\n");
  const ToolRun train = runTool(
      kMapTool,
      mapArgs({"--default-action", "go forward", "--attitude", path("attitude.jsonl"), "--train",
               path("train.jsonl"), "--save-rules", path("r.json"), mapSample(0), mapSample(1)}));
  ASSERT_EQ(train.exit_code, 0) << train.err;
  const ToolRun run =
      runTool(kMapTool, mapArgs({"--rules", path("r.json"), "--attitude", path("attitude.jsonl"),
                                 mapSample(0), mapSample(1)}));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::vector<json> frames = jsonLines(run);
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[0]["action"], "go forward");
  EXPECT_EQ(frames[1]["action"], "stop");
  EXPECT_EQ(frames[1]["attitude"]["pitch_deg"], 25.0);
}

// Odometry replaces the amount-of-motion prior of its frame's match: a right prediction widens the
// margin to the second best placement and keeps the motion; a wrong one (two cells too far) with a
// high cost pulls the match onto a wrong placement, which the score then rejects.
TEST_F(MapToolTest, OdometryReachesTheMatcher) {
  writeBytes(path("right.jsonl"),
             "{\"file\": \"frame_01.pcd\", \"dx\": 0.1, \"dy\": 0, \"dyaw_deg\": 1}\n");
  writeBytes(path("wrong.jsonl"),
             "{\"file\": \"frame_01.pcd\", \"dx\": 0.28, \"dy\": 0, \"dyaw_deg\": 0}\n");
  auto second = [&](std::vector<std::string> extra) {
    extra.push_back(mapSample(0));
    extra.push_back(mapSample(1));
    const ToolRun run = runTool(kMapTool, mapArgs(extra));
    EXPECT_EQ(run.exit_code, 0) << run.err;
    return jsonLines(run).at(1);
  };
  const json plain = second({});
  const json right = second({"--odometry", path("right.jsonl"), "--odometry-cost", "2,2"});
  const json wrong = second({"--odometry", path("wrong.jsonl"), "--odometry-cost", "2,2"});
  ASSERT_EQ(plain["motion"]["status"], "merged");
  ASSERT_EQ(right["motion"]["status"], "merged") << right.dump();
  EXPECT_NEAR(right["motion"]["dx"].get<double>(), plain["motion"]["dx"].get<double>(), 1e-6);
  EXPECT_GT(right["motion"]["margin_m"].get<double>(),
            plain["motion"]["margin_m"].get<double>() + 0.1);
  EXPECT_EQ(right["odometry"]["dx"], 0.1);
  EXPECT_EQ(wrong["motion"]["status"], "poor") << wrong.dump();
  EXPECT_TRUE(wrong["motion"]["dx"].is_null());
}

TEST_F(MapToolTest, OdometryFileErrorsNameTheLine) {
  writeBytes(path("odo.jsonl"), "# odometry\n{\"file\": \"frame_01.pcd\", \"dyaw_deg\": 400}\n");
  const ToolRun run = runTool(kMapTool, mapArgs({"--odometry", path("odo.jsonl"), mapSample(0)}));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find(path("odo.jsonl") + ":2"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("dyaw_deg"), std::string::npos) << run.err;
  EXPECT_TRUE(run.out.empty());
  writeBytes(path("odo2.jsonl"), "{\"file\": \"frame_09.pcd\", \"dx\": 0.1}\n");
  const ToolRun stray =
      runTool(kMapTool, mapArgs({"--odometry", path("odo2.jsonl"), mapSample(0)}));
  EXPECT_EQ(stray.exit_code, 1);
  EXPECT_NE(stray.err.find("frame_09.pcd' is not in the sequence"), std::string::npos) << stray.err;
}

TEST_F(MapToolTest, MapFilesHoldTheMergedBlocksAndThePath) {
  const ToolRun run = runTool(kMapTool, mapArgs({mapSamples(), "--map", path("out")}));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::vector<json> frames = jsonLines(run);
  ASSERT_EQ(frames.size(), 6u);
  pcl::PointCloud<MapBlockPoint> map;
  ASSERT_EQ(pcl::io::loadPCDFile(path("out/map.pcd"), map), 0);
  // As many blocks as the last frame says the map holds, each seen at least once, levels of the
  // set.
  EXPECT_EQ(map.size(), frames.back()["map_blocks"].get<std::size_t>());
  const std::vector<double> levels{0.05, 0.1, 0.2, 0.3, 0.4};
  for (const MapBlockPoint& p : map) {
    EXPECT_GE(p.observations, 1u);
    EXPECT_GE(p.confidence, 0.0f);
    EXPECT_LE(p.confidence, 1.0f);
    EXPECT_FLOAT_EQ(p.z, p.height);
    EXPECT_NE(std::find_if(levels.begin(), levels.end(),
                           [&](double l) { return std::abs(l - p.level) < 1e-6; }),
              levels.end());
  }
#ifdef PCL_TERRAIN_MAP_PNG_TEST
  EXPECT_GT(fs::file_size(path("out/map.png")), 2000u);
#endif
  for (const auto& e : fs::directory_iterator(path("out")))
    EXPECT_NE(e.path().filename().string()[0], '.') << "temporary left behind: " << e.path();
}
