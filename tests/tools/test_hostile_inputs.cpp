// Issue 15's corpus run through the tools: every malformed input gets its exit code and a message
// stating the reason, no crash, no hang (20 s), peak RSS under max(256 MB, 4x the input's size),
// valid JSON Lines on stdout, and the good cloud after a bad one is still processed.
#include "hostile_corpus.h"
#include "tool_inputs.h"
#include "tool_runner.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>

using namespace pcl_terrain;
using namespace pcl_terrain::test;
namespace fs = std::filesystem;

namespace hostile_test {

// Where the corpus lives; named at registration, written on first use (so that listing the tests,
// as ctest's discovery does, writes nothing).
const std::string& corpusDir() {
  static const std::string dir =
      (fs::temp_directory_path() / ("pcl_terrain_hostile_" + std::to_string(::getpid()))).string();
  return dir;
}

const std::vector<HostileCase>& corpus() {
  static const std::vector<HostileCase> cases = hostileCorpus(corpusDir(), false);
  return cases;
}

// Writes the corpus, the good cloud and the texton model once per process.
void writeCorpus() {
  static const bool written = [] {
    const std::string& d = corpusDir();
    fs::remove_all(d);
    fs::create_directories(d);
    // The good cloud that follows each bad one: an SR-3000 frame of a stepfield, as the tools
    // expect. First: the corpus's PLY variants are made of it.
    writeStepfieldFrame(d + "/good.pcd");
    hostileCorpus(d, true);
#ifdef PCL_TERRAIN_TEXTON_TOOL
    // Two classes of two noise photos (fixed seed): enough for a texton model to classify with.
    writeTinyTextonModel(d + "/photos", d + "/texton_model.json", 7);
#endif
    return true;
  }();
  (void)written;
}

// The corpus goes with the process.
struct CorpusCleanup : ::testing::Environment {
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(corpusDir(), ec);
  }
};
const auto* const kCleanup = ::testing::AddGlobalTestEnvironment(new CorpusCleanup);

std::vector<std::string> caseNames() {
  std::vector<std::string> names;
  for (const HostileCase& c : corpus()) names.push_back(c.name);
  return names;
}

const HostileCase& byName(const std::string& name) {
  return *std::find_if(corpus().begin(), corpus().end(),
                       [&](const HostileCase& c) { return c.name == name; });
}

// The largest regular file among the arguments [bytes].
std::uintmax_t largestInput(const std::vector<std::string>& args) {
  std::uintmax_t most = 0;
  for (const std::string& a : args) {
    std::error_code ec;
    if (fs::is_regular_file(a, ec)) most = std::max(most, fs::file_size(a, ec));
  }
  return most;
}

class HostileInput : public ::testing::TestWithParam<std::string> {};

TEST_P(HostileInput, NamedReasonNoCrashNoHangBoundedMemory) {
  const HostileCase& c = byName(GetParam());
  if (toolPath(c.tool).empty()) GTEST_SKIP() << c.tool << " is not built";
  writeCorpus();
  if (c.tool == "pcl_terrain_texton" && !fs::exists(corpusDir() + "/texton_model.json"))
    GTEST_FAIL() << "the corpus's texton model was not trained";
  RunOptions options;
  options.timeout_s = 20;
  const ToolRun run = runTool(toolPath(c.tool), c.args, options);
  const std::string all = run.out + run.err;
  // One line per case for docs/RELIABILITY.md (exit code, wall time, peak RSS).
  std::printf("[ hostile ] %-40s %-22s exit %d  %6.2f s  %7ld KiB\n", c.name.c_str(),
              c.tool.c_str(), run.exit_code, run.seconds, run.peak_rss_kb);
  EXPECT_NE(run.exit_code, 124) << "hung (killed after 20 s)";
  EXPECT_LT(run.exit_code, 128) << "died of signal " << run.exit_code - 128 << "\n" << all;
  EXPECT_EQ(run.exit_code, c.exit_code) << all;
  EXPECT_NE(all.find(c.reason), std::string::npos)
      << "expected the reason '" << c.reason << "' in:\n"
      << all;
  const long budget_kb =
      static_cast<long>(std::max<std::uintmax_t>(256u << 20, 4 * largestInput(c.args)) / 1024);
  EXPECT_LT(run.peak_rss_kb, budget_kb) << "peak RSS " << run.peak_rss_kb << " KiB";
  if (c.json_lines) {
    std::vector<nlohmann::json> records;
    ASSERT_NO_THROW(records = run.jsonLines()) << run.out;
    ASSERT_FALSE(records.empty());
    if (c.same_as_reference) {
      // Equal records but for the name and the timings: the PLY was read as the PCD was.
      ASSERT_EQ(records.size(), 2u) << run.out;
      for (nlohmann::json& r : records)
        for (auto it = r.begin(); it != r.end();)
          it = it.key() == "file" || it.key().find("ms") != std::string::npos ||
                       it.key().find("time") != std::string::npos
                   ? r.erase(it)
                   : std::next(it);
      EXPECT_EQ(records.front(), records.back());
      EXPECT_NE(records.front().value("status", ""), "error") << records.front().dump();
      return;
    }
    if (c.exit_code == 0) {  // a well-formed input that used to crash or mislead: read, not refused
      if (c.first_status.empty())
        EXPECT_NE(records.front().value("status", ""), "error") << records.front().dump();
      else
        EXPECT_EQ(records.front().value("status", ""), c.first_status) << records.front().dump();
      return;
    }
    EXPECT_EQ(records.front().value("status", ""), "error") << records.front().dump();
    if (c.good_input_too) {
      ASSERT_EQ(records.size(), 2u) << run.out;
      EXPECT_EQ(records.back().value("file", ""), corpusDir() + "/good.pcd");
      EXPECT_NE(records.back().value("status", ""), "error") << records.back().dump();
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Corpus, HostileInput, ::testing::ValuesIn(caseNames()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           return info.param;
                         });

TEST(HostileCorpus, HasAtLeastSixtyDistinctCases) {
  std::vector<std::string> names = caseNames();
  std::sort(names.begin(), names.end());
  EXPECT_EQ(std::adjacent_find(names.begin(), names.end()), names.end()) << "duplicate case names";
  EXPECT_GE(names.size(), 60u);
}

}  // namespace hostile_test
