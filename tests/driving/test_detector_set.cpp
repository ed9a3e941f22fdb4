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
       "axis": "forward", "max_cells": 3}
    ]})");
}

/// Expects fromJson to throw DrivingFileError with `fragment` after breaking the minimal file.
void detectorSetExpectError(const std::function<void(nlohmann::json&)>& breakIt, const std::string& fragment) {
  nlohmann::json j = detectorSetMinimal();
  breakIt(j);
  try {
    DetectorSet::fromJson(j, "d.json");
    ADD_FAILURE() << "expected DrivingFileError containing: " << fragment;
  } catch (const DrivingFileError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

std::string shippedPath(const std::string& file) { return rdr_test::sourceDir() + "/pcl_terrain/driving/data/" + file; }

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
  EXPECT_EQ(s.detectors()[1].min_cells, 1);  // default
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
  confidence[indexOf(blocks, 4, 0)] = 0.2;   // below 0.5: the tall block is ignored ...
  confidence[indexOf(blocks, 7, 0)] = std::nan("");  // ... NaN is not confident either, and with
  confidence[indexOf(blocks, 8, 0)] = 0.1;           // the line's last block hidden the gap has no far end
  f = s.detect(blocks, kCell, &confidence);
  EXPECT_FALSE(f[0].present);
  // Hidden blocks are missing ones: the gap now runs from a = 3 over the hidden post to a = 5,
  // and the one that ended at a = 7 has lost its far end.
  EXPECT_EQ(f[1].blocks, indicesOf(blocks, {{3, 0}, {5, 0}}));
  confidence.pop_back();
  EXPECT_THROW(s.detect(blocks, kCell, &confidence), std::invalid_argument);
  EXPECT_THROW(s.detect(blocks, 0.0), std::invalid_argument);
  const RdrCase c = DetectorSet::toCase(s.detect(blocks, kCell), {{"pitch_deg", 3.0}});
  EXPECT_EQ(c.features, (std::map<std::string, bool>{{"gap_front", true}, {"obstacle_front", true}}));
  EXPECT_EQ(c.numbers.at("pitch_deg"), 3.0);
}

TEST(DetectorSet, ErrorsNameTheFileDetectorAndKey) {
  detectorSetExpectError([](nlohmann::json& j) { j["detectors"][1]["pattern"] = "trench"; },
                         "d.json: detector 1 ('gap_front'): key 'pattern' is 'trench', not one of");
  detectorSetExpectError([](nlohmann::json& j) { j["detectors"][0]["min_height"] = 0.2; },
                         "d.json: detector 0 ('obstacle_front') (pattern tall_block): unknown key 'min_height'");
  detectorSetExpectError([](nlohmann::json& j) { j["detectors"][0]["min_rise"] = -0.1; },
                         "d.json: detector 0 ('obstacle_front'): key 'min_rise' is -0.1, must be in (0.0, inf]");
  detectorSetExpectError([](nlohmann::json& j) { j["detectors"][0]["min_rise"] = "high"; },
                         "key 'min_rise' must be a number");
  detectorSetExpectError([](nlohmann::json& j) { j["detectors"][0]["min_neighbours"] = 9; },
                         "key 'min_neighbours' is 9, must be in [1, 8]");
  detectorSetExpectError([](nlohmann::json& j) { j["detectors"][0]["region"]["forward"] = {5.5, 2.5}; },
                         "detector 0 ('obstacle_front'): key 'region.forward' is [5.5,2.5], needs min < max");
  detectorSetExpectError([](nlohmann::json& j) { j["detectors"][0]["region"].erase("left"); },
                         "key 'region.left' is missing");
  detectorSetExpectError([](nlohmann::json& j) { j["detectors"][1]["axis"] = "up"; }, "key 'axis' is 'up'");
  detectorSetExpectError([](nlohmann::json& j) { j["detectors"][1]["min_cells"] = 4; },
                         "key 'max_cells' is smaller than min_cells");
  detectorSetExpectError([](nlohmann::json& j) { j["detectors"][1]["name"] = "obstacle_front"; },
                         "detector 1: key 'name': detector name 'obstacle_front' is used twice");
  detectorSetExpectError([](nlohmann::json& j) { j["detectors"][1]["name"] = "Gap front"; },
                         "detector 1: key 'name': detector name 'Gap front' must be non-empty");
  detectorSetExpectError([](nlohmann::json& j) { j["detectors"][1].erase("name"); }, "detector 1: key 'name' is missing");
  detectorSetExpectError([](nlohmann::json& j) { j["detectors"][0]["name"] = "pitch_deg"; },
                         "key 'name' is also a number's name");
  detectorSetExpectError([](nlohmann::json& j) { j["robot"]["width_cells"] = 0; },
                         "d.json: robot: key 'width_cells' is 0, must be in (0.0, inf]");
  detectorSetExpectError([](nlohmann::json& j) { j["robot"]["height"] = 3; }, "d.json: robot: unknown key 'height'");
  detectorSetExpectError([](nlohmann::json& j) { j["detector"] = j["detectors"]; }, "d.json: unknown key 'detector'");
  detectorSetExpectError([](nlohmann::json& j) { j["version"] = 7; }, "d.json: unsupported version 7");
  detectorSetExpectError([](nlohmann::json& j) { j["numbers"] = {"pitch_deg", "pitch_deg"}; },
                         "key 'numbers' names 'pitch_deg' twice");
  detectorSetExpectError([](nlohmann::json& j) { j = nlohmann::json::array(); }, "d.json: the top level must be a JSON object");
}

TEST(DetectorSet, FileErrorsNameTheFileAndLine) {
  const fs::path dir = fs::temp_directory_path() / ("pcl_terrain_detset_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path p = dir / "detectors.json";
  std::ofstream(p) << "{\n  \"format\": \"pcl_terrain.detectors\",\n  \"version\": 1\n  \"detectors\": []\n}\n";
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
  // The seed's rules use only names the default detectors define.
  const RippleDownRules rules = RippleDownRules::load(shippedPath("rules_seed_example.json"), v);
  EXPECT_EQ(rules.rules().size(), 4u);
}

TEST(DetectorSet, BlocksToActionThroughTheShippedFiles) {
  const DetectorSet s = DetectorSet::load(shippedPath("detectors.json"));
  const RippleDownRules rules = RippleDownRules::load(shippedPath("rules_seed_example.json"), s.vocabulary());
  const auto act = [&](const std::vector<Block>& blocks) {
    return rules.infer(DetectorSet::toCase(s.detect(blocks, kCell), {{"pitch_deg", 0.0}, {"roll_deg", 0.0}})).conclusion;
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
