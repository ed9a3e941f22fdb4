#include "block_test_scenes.h"
#include "rdr_test_cases.h"

#include <pcl_terrain/driving/detector_set.h>
#include <pcl_terrain/driving/driving_data.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>

#include <unistd.h>

using namespace pcl_terrain;
using namespace pcl_terrain::block_test;
namespace fs = std::filesystem;

namespace {

nlohmann::json detectorSetMinimal() {
  return nlohmann::json::parse(R"({
    "format": "pcl_terrain.detectors", "version": 1,
    "robot": {"length_cells": 5, "width_cells": 4},
    "min_confidence": 0.5,
    "numbers": ["pitch_deg"],
    "detectors": [
      {"name": "obstacle_front", "pattern": "tall_block", "region": {"forward": [2.5, 5.5], "left": [-1.5, 1.5]},
       "min_rise": 0.1, "min_neighbours": 3},
      {"name": "gap_front", "pattern": "gap", "region": {"forward": [2.5, 8.5], "left": [-0.5, 0.5]},
       "axis": "forward", "low_height": -0.05, "min_cells": 1, "max_cells": 3, "missing_is_low": true}
    ]})");
}

/// Expects fromJson to throw DrivingFileError with `fragment` after breaking the minimal file.
void detectorSetExpectError(const std::function<void(nlohmann::json&)>& breakIt,
                            const std::string& fragment) {
  nlohmann::json j = detectorSetMinimal();
  breakIt(j);
  try {
    DetectorSet::fromJson(j, "d.json");
    ADD_FAILURE() << "expected DrivingFileError containing: " << fragment;
  } catch (const DrivingFileError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

std::string shippedPath(const std::string& file) {
  return rdr_test::sourceDir() + "/pcl_terrain/driving/data/" + file;
}

}  // namespace

TEST(DetectorSet, ParsesEveryKeyOfTheMinimalFile) {
  const DetectorSet s = DetectorSet::fromJson(detectorSetMinimal());
  ASSERT_EQ(s.detectors().size(), 2u);
  EXPECT_EQ(s.detectors()[0].name, "obstacle_front");
  EXPECT_EQ(s.detectors()[0].pattern, BlockPattern::TallBlock);
  EXPECT_DOUBLE_EQ(s.detectors()[0].min_rise, 0.1);
  EXPECT_DOUBLE_EQ(s.detectors()[0].region.forward_min, 2.5);
  EXPECT_DOUBLE_EQ(s.detectors()[0].region.left_max, 1.5);
  EXPECT_EQ(s.detectors()[1].pattern, BlockPattern::Gap);
  EXPECT_EQ(s.detectors()[1].max_cells, 3);
  EXPECT_EQ(s.detectors()[1].min_cells, 1);
  EXPECT_DOUBLE_EQ(s.detectors()[1].low_height, -0.05);
  EXPECT_TRUE(s.detectors()[1].missing_is_low);
  EXPECT_DOUBLE_EQ(s.getMinConfidence(), 0.5);
  EXPECT_DOUBLE_EQ(s.getFootprint().length_cells, 5.0);
  EXPECT_DOUBLE_EQ(s.getFootprint().centre_forward_cells, 0.0);
  const RdrVocabulary v = s.vocabulary();
  EXPECT_EQ(v.features, std::set<std::string>({"gap_front", "obstacle_front"}));
  EXPECT_EQ(v.numbers, std::set<std::string>({"pitch_deg"}));
}

TEST(DetectorSet, DetectsInFileOrderAndHidesLowConfidenceBlocks) {
  const DetectorSet s = DetectorSet::fromJson(detectorSetMinimal());
  std::vector<Block> blocks = flatField();
  setHeight(blocks, 4, 0, 0.25);
  removeBlock(blocks, 6, 0);
  std::vector<BlockFeature> f = s.detect(blocks, kCell);
  ASSERT_EQ(f.size(), 2u);
  EXPECT_EQ(f[0].name, "obstacle_front");
  EXPECT_EQ(f[0].blocks, indicesOf(blocks, {{4, 0}}));
  EXPECT_EQ(f[1].name, "gap_front");
  EXPECT_EQ(f[1].blocks, indicesOf(blocks, {{5, 0}, {7, 0}}));
  std::vector<double> confidence(blocks.size(), 1.0);
  confidence[indexOf(blocks, 4, 0)] = 0.2;           // below 0.5: the tall block is ignored ...
  confidence[indexOf(blocks, 7, 0)] = std::nan("");  // ... NaN is not confident either, and with
  confidence[indexOf(blocks, 8, 0)] = 0.1;  // the line's last block hidden the gap has no far end
  f = s.detect(blocks, kCell, &confidence);
  EXPECT_FALSE(f[0].present);
  // Hidden blocks are missing ones: the gap now runs from a = 3 over the hidden post to a = 5,
  // and the one that ended at a = 7 has lost its far end.
  EXPECT_EQ(f[1].blocks, indicesOf(blocks, {{3, 0}, {5, 0}}));
  confidence.pop_back();
  EXPECT_THROW(s.detect(blocks, kCell, &confidence), std::invalid_argument);
  EXPECT_THROW(s.detect(blocks, 0.0), std::invalid_argument);
  const RdrCase c = DetectorSet::toCase(s.detect(blocks, kCell), {{"pitch_deg", 3.0}});
  EXPECT_EQ(c.features,
            (std::map<std::string, bool>{{"gap_front", true}, {"obstacle_front", true}}));
  EXPECT_EQ(c.numbers.at("pitch_deg"), 3.0);
}

TEST(DetectorSet, PatternNamesRoundTrip) {
  for (BlockPattern p : {BlockPattern::TallBlock, BlockPattern::Hole, BlockPattern::Gap,
                         BlockPattern::Ridge, BlockPattern::Rut, BlockPattern::HighBlock,
                         BlockPattern::StepUp, BlockPattern::StepDown, BlockPattern::Unobserved})
    EXPECT_EQ(pcl_terrain::fromString<BlockPattern>(toString(p)), p) << toString(p);
  EXPECT_EQ(pcl_terrain::fromString<BlockPattern>("trench"), std::nullopt);
  EXPECT_EQ(toString(BlockPattern::StepDown), "step_down");
}

TEST(DetectorSet, ErrorsNameTheFileDetectorAndKey) {
  detectorSetExpectError([](nlohmann::json& j) { j["detectors"][1]["pattern"] = "trench"; },
                         "d.json: detector 1 ('gap_front'): key 'pattern' is 'trench', not one of "
                         "tall_block, hole, gap, ridge, rut, high_block, step_up, step_down, "
                         "unobserved");
  detectorSetExpectError(
      [](nlohmann::json& j) { j["detectors"][0]["min_height"] = 0.2; },
      "d.json: detector 0 ('obstacle_front') (pattern tall_block): unknown key 'min_height'");
  detectorSetExpectError(
      [](nlohmann::json& j) { j["detectors"][0]["min_rise"] = -0.1; },
      "d.json: detector 0 ('obstacle_front'): key 'min_rise' is -0.1, must be in (0.0, 100.0]");
  detectorSetExpectError([](nlohmann::json& j) { j["detectors"][0]["min_rise"] = "high"; },
                         "key 'min_rise' must be a number");
  detectorSetExpectError([](nlohmann::json& j) { j["detectors"][0]["min_neighbours"] = 9; },
                         "key 'min_neighbours' is 9, must be in [1, 8]");
  detectorSetExpectError(
      [](nlohmann::json& j) {
        j["detectors"][0]["region"]["forward"] = {5.5, 2.5};
      },
      "detector 0 ('obstacle_front'): key 'region.forward' is [5.5,2.5], needs min < max");
  detectorSetExpectError([](nlohmann::json& j) { j["detectors"][0]["region"].erase("left"); },
                         "key 'region.left' is missing");
  detectorSetExpectError(
      [](nlohmann::json& j) {
        j["detectors"][1]["region"]["left"] = {-0.5, 0.5, 1.0};
      },
      "detector 1 ('gap_front'): key 'region.left' must be [min, max] in cells");
  detectorSetExpectError(
      [](nlohmann::json& j) {
        j["detectors"][1]["region"] = {-0.5, 0.5};
      },
      "detector 1 ('gap_front'): key 'region' must be {\"forward\": [min, max]");
  detectorSetExpectError(
      [](nlohmann::json& j) {
        j["detectors"][0]["region"]["up"] = {0, 1};
      },
      "detector 0 ('obstacle_front'): region: unknown key 'up'");
  // Every threshold the pattern reads must be in the file.
  detectorSetExpectError(
      [](nlohmann::json& j) { j["detectors"][0].erase("min_rise"); },
      "detector 0 ('obstacle_front'): key 'min_rise' is missing (pattern tall_block needs "
      "min_rise, min_neighbours)");
  detectorSetExpectError(
      [](nlohmann::json& j) { j["detectors"][1].erase("missing_is_low"); },
      "detector 1 ('gap_front'): key 'missing_is_low' is missing (pattern gap needs axis, "
      "low_height, min_cells, max_cells, missing_is_low)");
  detectorSetExpectError(
      [](nlohmann::json& j) {
        j["detectors"][1] = {
            {"name", "side"}, {"pattern", "high_block"}, {"region", j["detectors"][0]["region"]}};
      },
      "detector 1 ('side'): key 'min_height' is missing (pattern high_block needs min_height)");
  detectorSetExpectError([](nlohmann::json& j) { j["detectors"][1]["axis"] = "up"; },
                         "key 'axis' is 'up'");
  detectorSetExpectError([](nlohmann::json& j) { j["detectors"][1]["min_cells"] = 4; },
                         "key 'max_cells' is smaller than min_cells");
  detectorSetExpectError([](nlohmann::json& j) { j["detectors"][1]["name"] = "obstacle_front"; },
                         "detector 1: key 'name': detector name 'obstacle_front' is used twice");
  detectorSetExpectError([](nlohmann::json& j) { j["detectors"][1]["name"] = "Gap front"; },
                         "detector 1: key 'name': detector name 'Gap front' must be non-empty");
  detectorSetExpectError([](nlohmann::json& j) { j["detectors"][1].erase("name"); },
                         "detector 1: key 'name' is missing");
  detectorSetExpectError([](nlohmann::json& j) { j["detectors"][0]["name"] = "pitch_deg"; },
                         "key 'name' is also a number's name");
  detectorSetExpectError([](nlohmann::json& j) { j["robot"]["width_cells"] = 0; },
                         "d.json: robot: key 'width_cells' is 0, must be in (0.0, 1000.0]");
  detectorSetExpectError([](nlohmann::json& j) { j["robot"]["height"] = 3; },
                         "d.json: robot: unknown key 'height'");
  detectorSetExpectError([](nlohmann::json& j) { j["detector"] = j["detectors"]; },
                         "d.json: unknown key 'detector'");
  detectorSetExpectError([](nlohmann::json& j) { j["version"] = 7; },
                         "d.json: unsupported version 7");
  detectorSetExpectError(
      [](nlohmann::json& j) {
        j["numbers"] = {"pitch_deg", "pitch_deg"};
      },
      "key 'numbers' names 'pitch_deg' twice");
  detectorSetExpectError([](nlohmann::json& j) { j = nlohmann::json::array(); },
                         "d.json: the top level must be a JSON object");
}

// Issue 30: absurd but finite numbers were taken (a 1e300-cell robot, a 1e300 confidence
// threshold that hides every block), and 2^64 - 1 was quoted as -1.
TEST(DetectorSet, AbsurdNumbersAreRefusedAsWritten) {
  detectorSetExpectError([](nlohmann::json& j) { j["robot"]["length_cells"] = 1e300; },
                         "d.json: robot: key 'length_cells' is 1e+300, must be in (0.0, 1000.0]");
  detectorSetExpectError(
      [](nlohmann::json& j) { j["robot"]["centre_forward_cells"] = -1001; },
      "d.json: robot: key 'centre_forward_cells' is -1001, must be in [-1000.0, 1000.0]");
  detectorSetExpectError([](nlohmann::json& j) { j["min_confidence"] = 1.5; },
                         "d.json: key 'min_confidence' is 1.5, must be in [0.0, 1.0]");
  detectorSetExpectError([](nlohmann::json& j) { j["min_confidence"] = -0.1; },
                         "d.json: key 'min_confidence' is -0.1, must be in [0.0, 1.0]");
  detectorSetExpectError(
      [](nlohmann::json& j) {
        j["detectors"][0]["region"]["forward"] = {-1e300, 1e300};
      },
      "detector 0 ('obstacle_front'): key 'region.forward' is [-1e+300,1e+300], must lie in "
      "[-1000.0, 1000.0] cells");
  detectorSetExpectError([](nlohmann::json& j) { j["detectors"][0]["min_rise"] = 100.5; },
                         "key 'min_rise' is 100.5, must be in (0.0, 100.0]");
  detectorSetExpectError([](nlohmann::json& j) { j["detectors"][1]["low_height"] = -1e9; },
                         "key 'low_height' is -1000000000.0, must be in [-100.0, 100.0]");
  detectorSetExpectError(
      [](nlohmann::json& j) { j["detectors"][0]["min_neighbours"] = 18446744073709551615ull; },
      "key 'min_neighbours' is 18446744073709551615, must be in [1, 8]");
  detectorSetExpectError([](nlohmann::json& j) { j["detectors"][0]["min_neighbours"] = 2.5; },
                         "key 'min_neighbours' must be an integer");
  detectorSetExpectError([](nlohmann::json& j) { j["version"] = 18446744073709551615ull; },
                         "d.json: unsupported version 18446744073709551615");
  // The bounds themselves are taken.
  nlohmann::json j = detectorSetMinimal();
  j["robot"]["length_cells"] = 1000.0;
  j["min_confidence"] = 1.0;
  j["detectors"][0]["min_rise"] = 100.0;
  const DetectorSet set = DetectorSet::fromJson(j, "d.json");
  EXPECT_DOUBLE_EQ(set.getFootprint().length_cells, 1000.0);
  EXPECT_DOUBLE_EQ(set.getMinConfidence(), 1.0);
  EXPECT_THROW(DetectorSet().setMinConfidence(2.0), std::invalid_argument);
}

TEST(DetectorSet, FileErrorsNameTheFileAndLine) {
  const fs::path dir =
      fs::temp_directory_path() / ("pcl_terrain_detset_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path p = dir / "detectors.json";
  std::ofstream(p)
      << "{\n  \"format\": \"pcl_terrain.detectors\",\n  \"version\": 1\n  \"detectors\": []\n}\n";
  try {
    DetectorSet::load(p.string());
    FAIL() << "expected DrivingFileError";
  } catch (const DrivingFileError& e) {
    EXPECT_NE(std::string(e.what()).find(p.string() + ": line 4, column "), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(DetectorSet::load((dir / "none.json").string()), DrivingFileError);
  fs::remove_all(dir);
}

TEST(DetectorSet, ShippedFilesLoadAndAgree) {
  const DetectorSet s = DetectorSet::load(shippedPath("detectors.json"));
  EXPECT_EQ(s.detectors().size(), 12u);
  std::set<BlockPattern> patterns;
  for (const BlockFeatureDetector& d : s.detectors()) patterns.insert(d.pattern);
  EXPECT_EQ(patterns.size(), 9u);  // every pattern type is shown in the default file
  const RdrVocabulary v = s.vocabulary();
  EXPECT_EQ(v.numbers, std::set<std::string>({"pitch_deg", "roll_deg"}));
  EXPECT_EQ(v.features,
            std::set<std::string>({"obstacle_front", "obstacle_left", "obstacle_right",
                                   "hole_front", "gap_front", "ridge_along", "rut_along",
                                   "block_left_side", "block_right_side", "step_up_front",
                                   "step_down_front", "unobserved_front"}));
  // The seed's rules use only names the default detectors define ...
  const RippleDownRules rules = RippleDownRules::load(shippedPath("rules_seed_example.json"), v);
  EXPECT_EQ(rules.rules().size(), 4u);
  std::set<std::string> used;
  for (const RdrRule& r : rules.rules())
    for (const RdrCondition& k : r.conditions) used.insert(k.name);
  EXPECT_EQ(used, std::set<std::string>({"obstacle_front", "obstacle_left", "hole_front"}));
  // ... so a detector file without one of them cannot run the seed's rules.
  RdrVocabulary without = v;
  without.features.erase("hole_front");
  EXPECT_THROW(RippleDownRules::load(shippedPath("rules_seed_example.json"), without),
               UnknownFeatureError);
}

TEST(DetectorSet, BlocksToActionThroughTheShippedFiles) {
  const DetectorSet s = DetectorSet::load(shippedPath("detectors.json"));
  const RippleDownRules rules =
      RippleDownRules::load(shippedPath("rules_seed_example.json"), s.vocabulary());
  const auto act = [&](const std::vector<Block>& blocks) {
    return rules
        .infer(
            DetectorSet::toCase(s.detect(blocks, kCell), {{"pitch_deg", 0.0}, {"roll_deg", 0.0}}))
        .conclusion;
  };
  std::vector<Block> blocks = flatField(-3, 8, -6, 6);
  EXPECT_EQ(act(blocks), "go forward");
  setHeight(blocks, 4, 0, 0.3);  // a post in front
  EXPECT_EQ(act(blocks), "go left");
  setHeight(blocks, 2, 3, 0.3);  // and one ahead on the left
  EXPECT_EQ(act(blocks), "go right");
  setHeight(blocks, 4, 0, 0.0);
  setHeight(blocks, 2, 3, 0.0);
  setHeight(blocks, 3, -1, -0.2);  // a hole in front
  EXPECT_EQ(act(blocks), "reverse");
}

namespace {

/// Names of the features present, sorted.
std::set<std::string> detectorSetPresent(const std::vector<BlockFeature>& features) {
  std::set<std::string> names;
  for (const BlockFeature& f : features)
    if (f.present) names.insert(f.name);
  return names;
}

const BlockFeature& detectorSetFeature(const std::vector<BlockFeature>& features,
                                       const std::string& name) {
  for (const BlockFeature& f : features)
    if (f.name == name) return f;
  throw std::out_of_range("no feature " + name);
}

}  // namespace

// The seed's examples through the shipped detectors (robot 5 x 4 cells centred at the origin,
// block (a, b) centred at (a, b) cells): exactly which features appear and which blocks did it.

TEST(DetectorSetSeedExamples, TallBlockInFrontSurroundedByLowerBlocks) {
  const DetectorSet s = DetectorSet::load(shippedPath("detectors.json"));
  std::vector<Block> blocks = flatField(-3, 9, -6, 6);
  EXPECT_TRUE(detectorSetPresent(s.detect(blocks, kCell)).empty());  // flat ground: nothing
  setHeight(blocks, 4, 0, 0.3);
  const auto f = s.detect(blocks, kCell);
  EXPECT_EQ(detectorSetPresent(f), std::set<std::string>({"obstacle_front"}));
  EXPECT_EQ(detectorSetFeature(f, "obstacle_front").blocks, indicesOf(blocks, {{4, 0}}));
  // Two tall blocks side by side: neither is above all its neighbours, so no "obstacle" post.
  setHeight(blocks, 4, 1, 0.3);
  EXPECT_FALSE(detectorSetFeature(s.detect(blocks, kCell), "obstacle_front").present);
}

TEST(DetectorSetSeedExamples, GapSmallerThanTheRobotInFront) {
  const DetectorSet s = DetectorSet::load(shippedPath("detectors.json"));
  std::vector<Block> blocks = flatField(-3, 9, -6, 6);
  std::vector<std::pair<int, int>> gap;
  for (int b = -2; b <= 1; ++b) {  // a trench two cells long across the robot's whole width
    setHeight(blocks, 5, b, -0.2);
    setHeight(blocks, 6, b, -0.2);
    for (int a = 4; a <= 7; ++a) gap.push_back({a, b});
  }
  const auto f = s.detect(blocks, kCell);
  EXPECT_EQ(detectorSetPresent(f), std::set<std::string>({"gap_front"}));
  EXPECT_EQ(detectorSetFeature(f, "gap_front").blocks, indicesOf(blocks, gap));
  // Unseen instead of low (the robot cannot see into a trench): still a gap (missing_is_low).
  std::vector<Block> unseen = flatField(-3, 9, -6, 6);
  for (int b = -2; b <= 1; ++b) {
    removeBlock(unseen, 5, b);
    removeBlock(unseen, 6, b);
  }
  std::vector<std::pair<int, int>> rims;
  for (int b = -2; b <= 1; ++b) rims.insert(rims.end(), {{4, b}, {7, b}});
  const auto g = s.detect(unseen, kCell);
  EXPECT_EQ(detectorSetPresent(g), std::set<std::string>({"gap_front"}));
  EXPECT_EQ(detectorSetFeature(g, "gap_front").blocks, indicesOf(unseen, rims));
}

TEST(DetectorSetSeedExamples, RidgeAlongTheDirectionOfTravelButNotAcrossIt) {
  const DetectorSet s = DetectorSet::load(shippedPath("detectors.json"));
  std::vector<Block> blocks = flatField(-3, 9, -6, 6);
  for (int a = 0; a <= 4; ++a) setHeight(blocks, a, 0, 0.1);
  const auto f = s.detect(blocks, kCell);
  EXPECT_EQ(detectorSetPresent(f), std::set<std::string>({"ridge_along"}));
  EXPECT_EQ(detectorSetFeature(f, "ridge_along").blocks,
            indicesOf(blocks, {{0, 0}, {1, 0}, {2, 0}, {3, 0}, {4, 0}}));
  // The same ridge across the direction of travel is not dangerous in this way: nothing fires.
  std::vector<Block> across = flatField(-3, 9, -6, 6);
  for (int b = -2; b <= 2; ++b) setHeight(across, 3, b, 0.1);
  EXPECT_TRUE(detectorSetPresent(s.detect(across, kCell)).empty());
}

TEST(DetectorSetSeedExamples, BlockAboutToHitTheSide) {
  const DetectorSet s = DetectorSet::load(shippedPath("detectors.json"));
  std::vector<Block> blocks = flatField(-3, 9, -6, 6);
  for (int a = -1; a <= 1; ++a) setHeight(blocks, a, 2, 0.2);  // a wall along the left side
  setHeight(blocks, -2, 2, 0.1);                               // too low to hit anything
  const auto f = s.detect(blocks, kCell);
  EXPECT_EQ(detectorSetPresent(f), std::set<std::string>({"block_left_side"}));
  EXPECT_EQ(detectorSetFeature(f, "block_left_side").blocks,
            indicesOf(blocks, {{-1, 2}, {0, 2}, {1, 2}}));
  // Mirrored to the right side (the region y in [-3, -2) cells holds b = -3).
  std::vector<Block> right = flatField(-3, 9, -6, 6);
  for (int a = -1; a <= 1; ++a) setHeight(right, a, -3, 0.2);
  const auto g = s.detect(right, kCell);
  EXPECT_EQ(detectorSetPresent(g), std::set<std::string>({"block_right_side"}));
  EXPECT_EQ(detectorSetFeature(g, "block_right_side").blocks,
            indicesOf(right, {{-1, -3}, {0, -3}, {1, -3}}));
  // A single post there is also a tall block ahead on the right.
  std::vector<Block> post = flatField(-3, 9, -6, 6);
  setHeight(post, 0, -3, 0.2);
  EXPECT_EQ(detectorSetPresent(s.detect(post, kCell)),
            std::set<std::string>({"block_right_side", "obstacle_right"}));
}

TEST(DetectorSetSeedExamples, AFrameWithoutBlocksIsUnobservedAndNothingElse) {
  const DetectorSet s = DetectorSet::load(shippedPath("detectors.json"));
  const auto f = s.detect({}, kCell);
  ASSERT_EQ(f.size(), 12u);
  EXPECT_EQ(detectorSetPresent(f), std::set<std::string>({"unobserved_front"}));
  for (const BlockFeature& k : f) EXPECT_TRUE(k.blocks.empty()) << k.name;
}

TEST(DetectorSetSeedExamples, LowConfidenceBlocksAreUnobserved) {
  DetectorSet s = DetectorSet::load(shippedPath("detectors.json"));
  s.setMinConfidence(0.5);
  std::vector<Block> blocks = flatField(-3, 9, -6, 6);
  setHeight(blocks, 4, 0, 0.3);
  std::vector<double> confidence(blocks.size(), 0.9);
  // The front region (a = 3..5, b = -2..1) seen with low confidence: the post vanishes and most
  // of the region counts as unseen (7 of its 12 positions).
  for (const auto& ab :
       std::vector<std::pair<int, int>>{{3, -2}, {3, -1}, {3, 0}, {3, 1}, {4, -2}, {4, -1}, {4, 0}})
    confidence[indexOf(blocks, ab.first, ab.second)] = 0.3;
  const auto f = s.detect(blocks, kCell, &confidence);
  EXPECT_EQ(detectorSetPresent(f), std::set<std::string>({"unobserved_front"}));
  confidence[indexOf(blocks, 4, 0)] = 0.5;  // at the threshold: used
  EXPECT_EQ(detectorSetPresent(s.detect(blocks, kCell, &confidence)),
            std::set<std::string>({"obstacle_front", "unobserved_front"}));
}
