#include "rdr_test_cases.h"
#include "support/test_files.h"

#include <pcl_terrain/driving/driving_data.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <limits>
#include <cmath>
#include <fstream>
#include <sstream>

#include <unistd.h>

using namespace pcl_terrain;
using namespace pcl_terrain::rdr_test;
namespace fs = std::filesystem;

namespace {

/// A fresh directory per test under the system temp dir.
fs::path rdrFileTempDir(const std::string& name) {
  return test::makeTempDir("rdr_" + name);
}

/// Expects load() to throw E with every fragment in the message.
template <typename E>
void rdrFileExpectLoadError(const fs::path& p, const std::vector<std::string>& fragments,
                            const RdrVocabulary& vocabulary = {}) {
  try {
    RippleDownRules::load(p.string(), vocabulary);
    ADD_FAILURE() << "expected an error loading " << p;
  } catch (const E& e) {
    for (const std::string& f : fragments)
      EXPECT_NE(std::string(e.what()).find(f), std::string::npos) << e.what();
  }
}

std::string seedExamplePath() {
  return sourceDir() + "/pcl_terrain/driving/data/rules_seed_example.json";
}

}  // namespace

TEST(RdrFile, SaveLoadRoundTripIsByteStable) {
  const fs::path dir = rdrFileTempDir("roundtrip");
  RippleDownRules t = seedTree();
  t.addRule(seedCase(true, false, false, 31.7), "stop",
            {RdrCondition::number("pitch_deg", RdrOp::Greater, 0.1 + 0.2)});
  t.addRule(seedCase(false, false, false, -1e-7), "creep",
            {RdrCondition::number("pitch_deg", RdrOp::LessEqual, -1e-8)});
  const fs::path a = dir / "a.json", b = dir / "b.json";
  t.save(a.string());
  const RippleDownRules back = RippleDownRules::load(a.string());
  back.save(b.string());
  EXPECT_EQ(test::readBytes(a), test::readBytes(b));
  EXPECT_EQ(back.toJson(), t.toJson());
  EXPECT_EQ(back.toText(), t.toText());
  EXPECT_EQ(back.rule(4).conditions[0].threshold, 0.1 + 0.2);  // doubles survive exactly
  for (const RdrCase& c : {seedCase(true, false, false, 31.7), seedCase(false, false, false, -1e-7),
                           seedCase(false, false, true), seedCase(true, true, false)})
    EXPECT_EQ(back.infer(c).fired, t.infer(c).fired);
  // Only the file itself is left: the temporary was renamed into place.
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(dir)) files += e.is_regular_file() ? 1 : 0;
  EXPECT_EQ(files, 2u);
  fs::remove_all(dir);
}

TEST(RdrFile, UnknownAttitudeIsNotStoredSoTheFileLoads) {
  // Attitude missing for a frame (NaN): the cornerstone keeps only known numbers, the file loads
  // and the tree decides the same.
  const fs::path dir = rdrFileTempDir("nan");
  RippleDownRules t("go forward");
  RdrCase c = seedCase(true, false, false);
  c.numbers["pitch_deg"] = std::nan("");
  c.numbers["roll_deg"] = std::numeric_limits<double>::infinity();
  t.addRule(c, "go left", {RdrCondition::present("obstacle_front")});
  EXPECT_TRUE(t.rule(1).cornerstone->numbers.empty());
  t.save((dir / "r.json").string());
  const RippleDownRules back = RippleDownRules::load((dir / "r.json").string());
  EXPECT_EQ(back.toJson(), t.toJson());
  EXPECT_EQ(back.infer(c).fired, std::vector<int>({0, 1}));
  fs::remove_all(dir);
}

TEST(RdrFile, ShippedSeedExampleIsTheSeedTreeAndRewritesItselfByteForByte) {
  const RippleDownRules t = RippleDownRules::load(seedExamplePath());
  EXPECT_EQ(t.toText(), seedTree().toText());
  for (int m = 0; m < 8; ++m) {
    const RdrCase c = seedCase(m & 1, m & 2, m & 4);
    EXPECT_EQ(t.infer(c).fired, seedTree().infer(c).fired) << m;
  }
  EXPECT_EQ(t.toJson().dump(2) + "\n", test::readBytes(seedExamplePath()));
  EXPECT_EQ(drivingDataPath("no_such_file.json").find("no_such_file.json") != std::string::npos,
            true);
}

TEST(RdrFile, ParseErrorsNameTheFileAndLine) {
  const fs::path dir = rdrFileTempDir("corrupt");
  const fs::path p = dir / "rules.json";
  test::writeBytes(
      p, "{\n  \"format\": \"pcl_terrain.rdr\",\n  \"version\": 1,,\n  \"rules\": []\n}\n");
  rdrFileExpectLoadError<DrivingFileError>(p, {p.string(), "line 3", "not valid JSON"});
  // Truncated half-way through a valid file.
  const std::string full = test::readBytes(seedExamplePath());
  test::writeBytes(p, full.substr(0, full.size() / 2));
  rdrFileExpectLoadError<DrivingFileError>(p, {p.string(), "line ", "not valid JSON"});
  rdrFileExpectLoadError<DrivingFileError>(dir / "missing.json", {"missing.json: cannot open"});
  rdrFileExpectLoadError<DrivingFileError>(dir, {dir.string() + ": is a directory, not a file"});
  test::writeBytes(p, "");
  rdrFileExpectLoadError<DrivingFileError>(p, {p.string() + ": line 1, column 1: not valid JSON"});
  fs::remove_all(dir);
}

TEST(RdrFile, RefusesUnknownVersionsAndFormats) {
  const fs::path dir = rdrFileTempDir("version");
  const fs::path p = dir / "rules.json";
  nlohmann::json j = seedTree().toJson();
  j["version"] = 2;
  test::writeBytes(p, j.dump(2));
  rdrFileExpectLoadError<DrivingFileError>(
      p, {p.string(), "unsupported version 2 (this build reads version 1)"});
  j.erase("version");
  test::writeBytes(p, j.dump(2));
  rdrFileExpectLoadError<DrivingFileError>(p, {"key 'version' must be an integer"});
  j = seedTree().toJson();
  j["format"] = "pcl_terrain.detectors";
  test::writeBytes(p, j.dump(2));
  rdrFileExpectLoadError<DrivingFileError>(p, {"key 'format' must be \"pcl_terrain.rdr\""});
  fs::remove_all(dir);
}

TEST(RdrFile, UnknownFeatureNamesTheRule) {
  const fs::path dir = rdrFileTempDir("vocab");
  const fs::path p = dir / "rules.json";
  nlohmann::json j = seedTree().toJson();
  j["rules"][3]["conditions"][0]["feature"] = "hole_in_front";
  j["rules"][3]["cornerstone"]["features"]["hole_in_front"] = true;
  test::writeBytes(p, j.dump(2));
  RdrVocabulary v;
  v.features = {"obstacle_front", "obstacle_left", "hole_front"};
  rdrFileExpectLoadError<UnknownFeatureError>(
      p, {p.string(), "rule 3", "unknown feature 'hole_in_front'"}, v);
  EXPECT_NO_THROW(RippleDownRules::load(p.string()));  // no vocabulary, no check
  fs::remove_all(dir);
}

TEST(RdrFile, StructuralErrorsNameTheRule) {
  const fs::path dir = rdrFileTempDir("structure");
  const fs::path p = dir / "rules.json";
  const nlohmann::json good = seedTree().toJson();
  const auto expectBroken = [&](const std::function<void(nlohmann::json&)>& breakIt,
                                const std::string& fragment) {
    nlohmann::json j = good;
    breakIt(j);
    test::writeBytes(p, j.dump(2));
    rdrFileExpectLoadError<DrivingFileError>(p, {p.string(), fragment});
  };
  expectBroken(
      [](nlohmann::json& j) { j["rules"][2]["cornerstone"]["features"]["obstacle_left"] = false; },
      "rule 2: contradicts its cornerstone: condition 'obstacle_left' does not hold for it");
  expectBroken([](nlohmann::json& j) { j["rules"][1]["if_not"] = 7; },
               "rule 1: 'if_not' names rule 7");
  expectBroken([](nlohmann::json& j) { j["rules"][3]["except"] = 2; },
               "rule 2 hangs on two branches (rules 1 and 3)");
  expectBroken([](nlohmann::json& j) { j["rules"][1]["if_not"] = nullptr; },
               "rule 3 is not reachable from rule 0");
  expectBroken([](nlohmann::json& j) { j["rules"][2]["id"] = 5; }, "rule 2: 'id' is 5, must be 2");
  expectBroken([](nlohmann::json& j) { j["rules"][2]["id"] = 1; },
               "rule 2: duplicate id 1 (rule 1 already has it");
  expectBroken([](nlohmann::json& j) { j["rules"][3].erase("id"); }, "rule 3: 'id' is missing");
  expectBroken([](nlohmann::json& j) { j["rules"][1].erase("conclusion"); },
               "rule 1: 'conclusion' is missing");
  expectBroken([](nlohmann::json& j) { j["rules"][2].erase("conditions"); },
               "rule 2: 'conditions' is missing");
  expectBroken([](nlohmann::json& j) { j["rules"][2]["except"] = 4; },
               "rule 2: 'except' names rule 4, which is not another rule of the file (ids 1..3)");
  expectBroken([](nlohmann::json& j) { j["rules"][2]["except"] = 2; },
               "rule 2: 'except' names rule 2");
  // Issue 30: 2^64 - 1 was quoted as -1 (read through get<long long>).
  expectBroken([](nlohmann::json& j) { j["rules"][2]["id"] = 18446744073709551615ull; },
               "rule 2: 'id' is 18446744073709551615, must be 2");
  expectBroken([](nlohmann::json& j) { j["rules"][2]["except"] = 18446744073709551615ull; },
               "rule 2: 'except' names rule 18446744073709551615, which is not another rule");
  expectBroken([](nlohmann::json& j) { j["rules"][2]["id"] = 2.5; },
               "rule 2: 'id' must be an integer");
  expectBroken([](nlohmann::json& j) { j["version"] = 18446744073709551615ull; },
               "unsupported version 18446744073709551615 (this build reads version 1)");
  // Rule 1's cornerstone edited to have an obstacle at left: rule 2 now decides it.
  expectBroken(
      [](nlohmann::json& j) { j["rules"][1]["cornerstone"]["features"]["obstacle_left"] = true; },
      "rule 1: its cornerstone case is decided by rule 2 ('go right'), not by rule 1 ('go left')");
  // Hung on the default rule's if-not branch, which is never taken (the default always holds).
  expectBroken(
      [](nlohmann::json& j) {
        j["rules"][1]["if_not"] = nullptr;
        j["rules"][0]["if_not"] = 3;
      },
      "rule 3: its cornerstone case is decided by rule 0 ('go forward'), not by rule 3 "
      "('reverse')");
  expectBroken(
      [](nlohmann::json& j) { j["rules"][3]["cornerstone"]["numbers"]["pitch_deg"] = "flat"; },
      "rule 3: cornerstone number 'pitch_deg' must be a number");
  expectBroken([](nlohmann::json& j) { j["rules"][0]["conditions"] = j["rules"][1]["conditions"]; },
               "rule 0: the default rule must have no conditions");
  expectBroken([](nlohmann::json& j) { j["rules"][1]["conditions"][0]["op"] = ">"; },
               "rule 1: condition 0: unknown key 'op'");
  expectBroken([](nlohmann::json& j) { j["rules"][1]["cornerstone"] = nullptr; },
               "rule 1: 'cornerstone' is missing");
  expectBroken([](nlohmann::json& j) { j["rules"][1]["conclusion"] = 3; },
               "rule 1: 'conclusion' must be a non-empty string");
  expectBroken([](nlohmann::json& j) { j["rules"][1]["then"] = "go left"; },
               "rule 1: unknown key 'then'");
  expectBroken([](nlohmann::json& j) { j["rules"] = nlohmann::json::array(); },
               "'rules' must be a non-empty array");
  expectBroken(
      [](nlohmann::json& j) {
        j["rules"][2]["conditions"][0] = {{"number", "pitch_deg"}, {"op", "=="}, {"value", 3}};
      },
      "rule 2: condition 0: unknown operator '=='");
  fs::remove_all(dir);
}

namespace {

/// The names in a directory, sorted (to see that no temporary file was left behind).
std::vector<std::string> rdrFileListing(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace

TEST(RdrFile, FailedSaveNamesTheFileAndLeavesTheOldOneAlone) {
  const fs::path dir = rdrFileTempDir("atomic");
  const fs::path p = dir / "rules.json";
  seedTree().save(p.string());
  const std::string before = test::readBytes(p);
  try {
    RippleDownRules("stop").save((dir / "no_dir" / "rules.json").string());
    FAIL() << "expected DrivingFileError";
  } catch (const DrivingFileError& e) {
    EXPECT_NE(std::string(e.what()).find("no_dir/rules.json: output directory"), std::string::npos)
        << e.what();
  }
  // The target is a directory (a rename would fail): refused, the directory and its content stay.
  const fs::path target_dir = dir / "taken";
  fs::create_directories(target_dir);
  test::writeBytes(target_dir / "inside.txt", "keep");
  try {
    RippleDownRules("stop").save(target_dir.string());
    FAIL() << "expected DrivingFileError";
  } catch (const DrivingFileError& e) {
    EXPECT_NE(std::string(e.what()).find(target_dir.string() + ": output path is a directory"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(test::readBytes(target_dir / "inside.txt"), "keep");
  EXPECT_EQ(test::readBytes(p), before);
  EXPECT_EQ(rdrFileListing(dir), std::vector<std::string>({"rules.json", "taken"}));
  fs::remove_all(dir);
}

TEST(RdrFile, SaveIntoADirectoryThatTakesNoFilesLeavesNothing) {
  // /proc takes no new files even for root: the temporary cannot be created.
  const std::string p = "/proc/pcl_terrain_rdr_" + std::to_string(::getpid()) + ".json";
  try {
    seedTree().save(p);
    FAIL() << "expected DrivingFileError";
  } catch (const DrivingFileError& e) {
    EXPECT_NE(std::string(e.what()).find(p + ": writing failed: cannot create the temporary file"),
              std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(fs::exists(p));
}

TEST(RdrFile, SaveIntoAReadOnlyDirectoryKeepsTheOldFile) {
  if (::geteuid() == 0)
    GTEST_SKIP() << "root writes into read-only directories; covered by the /proc test";
  const fs::path dir = rdrFileTempDir("readonly");
  const fs::path p = dir / "rules.json";
  seedTree().save(p.string());
  const std::string before = test::readBytes(p);
  fs::permissions(dir, fs::perms::owner_read | fs::perms::owner_exec);
  EXPECT_THROW(RippleDownRules("stop").save(p.string()), DrivingFileError);
  fs::permissions(dir, fs::perms::owner_all);
  EXPECT_EQ(test::readBytes(p), before);
  EXPECT_EQ(rdrFileListing(dir), std::vector<std::string>({"rules.json"}));
  fs::remove_all(dir);
}
