// The common input layer's guards: JSON nesting and repeated keys, directory walks through link
// loops, and the atomic writer's clean-up of a killed writer's temporaries.
#include "support/test_files.h"

#include <pcl_terrain/common/atomic_write.h>
#include <pcl_terrain/common/input_files.h>
#include <pcl_terrain/common/json_input.h>
#include <pcl_terrain/common/text_file.h>

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

using namespace pcl_terrain;
namespace fs = std::filesystem;

namespace {

fs::path freshDir(const std::string& tag) {
  return test::makeTempDir("safe_" + tag);
}

TEST(ParseJson, RefusesDeepNestingAndRepeatedKeysWithTheirReason) {
  EXPECT_EQ(io::parseJson(R"({"a": [1, {"b": 2}]})")["a"][1]["b"], 2);
  const std::string deep = std::string(5000, '[') + std::string(5000, ']');
  try {
    io::parseJson(deep);
    FAIL() << "5,000 levels accepted";
  } catch (const io::JsonInputError& e) {
    EXPECT_NE(std::string(e.what()).find("nested deeper than 64"), std::string::npos) << e.what();
  }
  try {
    io::parseJson(R"({"file": "a.pcd", "action": "go", "file": "b.pcd"})");
    FAIL() << "a repeated key accepted";
  } catch (const io::JsonInputError& e) {
    EXPECT_NE(std::string(e.what()).find("key \"file\" appears twice"), std::string::npos)
        << e.what();
  }
  // The same key in two objects is fine.
  EXPECT_NO_THROW(io::parseJson(R"([{"file": 1}, {"file": 2}])"));
  try {
    io::parseJson("{\n  \"a\": 1,,\n}");
    FAIL();
  } catch (const io::JsonInputError& e) {
    EXPECT_NE(std::string(e.what()).find("line 2"), std::string::npos) << e.what();
  }
}

TEST(ReadTextFile, RefusesFifosAndOversizedFiles) {
  const fs::path d = freshDir("text");
  const fs::path fifo = d / "fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string text, error;
  EXPECT_FALSE(
      io::readTextFile(fifo.string(), text, error));  // returns at once instead of blocking
  EXPECT_EQ(error, "not a regular file");
  std::ofstream(d / "big") << std::string(2000, 'x');
  EXPECT_FALSE(io::readTextFile((d / "big").string(), text, error, 1000));
  EXPECT_NE(error.find("larger than 1000 bytes"), std::string::npos);
  fs::remove_all(d);
}

TEST(ExpandInputs, FollowsLinksOnceAndEndsInLoops) {
  const fs::path d = freshDir("walk");
  fs::create_directories(d / "real" / "sub");
  std::ofstream(d / "real" / "sub" / "a.pcd") << "x";
  std::ofstream(d / "real" / "b.pcd") << "x";
  fs::create_directory_symlink(d / "real", d / "real" / "sub" / "loop");  // into an ancestor
  fs::create_directory_symlink(d / "real" / "sub", d / "linked");         // a second way in
  const io::InputList list = io::expandInputs({d.string()}, {".pcd"});
  ASSERT_TRUE(list.errors.empty());
  // Each file once, under its shortest path; the loop into an ancestor is not entered.
  EXPECT_EQ(list.files, (std::vector<std::string>{(d / "linked" / "a.pcd").string(),
                                                  (d / "real" / "b.pcd").string()}));
  fs::remove_all(d);
}

TEST(StaleTemporaries, AKilledWritersTemporaryGoesWithTheNextWrite) {
  const fs::path d = freshDir("stale");
  // A temporary of a process that no longer exists (pid 2^22 + 7 is beyond Linux's default
  // pid_max), and one of this process, which is alive.
  const fs::path stale = d / ".out.json.4194311.0.tmp",
                 alive = d / (".out.json." + std::to_string(::getpid()) + ".9.tmp");
  std::ofstream(stale) << "half";
  std::ofstream(alive) << "writing";
  std::string error;
  ASSERT_TRUE(io::writeTextAtomically((d / "out.json").string(), "{}\n", error)) << error;
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_TRUE(fs::exists(alive));
  EXPECT_TRUE(fs::exists(d / "out.json"));
  fs::remove_all(d);
}

}  // namespace
