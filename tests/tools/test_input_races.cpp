// Issue 30's races: an input replaced while a tool reads it. A PNG swapped by rename or rewritten
// in place during `texton classify` crashed it in 24 and 30 of 60 runs (VTK's reader looked at the
// disk again after our check), and a PLY the header check would refuse, rewritten after the check,
// was parsed from the disk again (11 of 60 runs cost 600 MB). Each tool now reads a file once and
// checks and decodes the same bytes: each race must come out clean in 60 of 60 runs: no signal,
// no hang, exit 0 with a result or exit 1 with a reason naming the file, RSS under 256 MB.
#include "support/hand_made_images.h"
#include "support/temp_dir_test.h"
#include "tool_inputs.h"
#include "tool_runner.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <thread>

using namespace pcl_terrain::test;
namespace fs = std::filesystem;

namespace input_races_test {

constexpr int kRuns = 60;
constexpr long kRssBudgetKb = 256 * 1024;

std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// How the file changes under the tool.
enum class Change { kRename, kInPlace };

// Runs `tool args` kRuns times while another thread keeps replacing `target` with `a` then `b`.
// Every run must end cleanly; a failure must name `target` and say one of `reasons`. Returns how
// many runs succeeded (printed beside the failures, for the record).
int raceSixtyRuns(const std::string& tool, const std::vector<std::string>& args,
                  const std::string& target, const std::string& a, const std::string& b,
                  Change change, const std::vector<std::string>& reasons) {
  std::atomic<bool> stop{false};
  std::thread changer([&] {
    const std::string tmp = target + ".tmp";
    for (int i = 0; !stop; ++i) {
      const std::string& bytes = i % 2 ? b : a;
      if (change == Change::kRename) {
        std::ofstream(tmp, std::ios::binary | std::ios::trunc) << bytes;
        fs::rename(tmp, target);
      } else {
        // Truncated, then written in two halves: a reader can see any prefix of either file.
        std::ofstream out(target, std::ios::binary | std::ios::trunc);
        out.write(bytes.data(), static_cast<std::streamsize>(bytes.size() / 2));
        out.flush();
        out.write(bytes.data() + bytes.size() / 2,
                  static_cast<std::streamsize>(bytes.size() - bytes.size() / 2));
      }
    }
  });
  int ok = 0, refused = 0;
  RunOptions options;
  options.timeout_s = 20;
  for (int run = 0; run < kRuns; ++run) {
    const ToolRun r = runTool(tool, args, options);
    const std::string all = r.out + r.err;
    EXPECT_NE(r.exit_code, 124) << "run " << run << " hung";
    EXPECT_LT(r.exit_code, 128) << "run " << run << " died of signal " << r.exit_code - 128;
    EXPECT_LT(r.peak_rss_kb, kRssBudgetKb) << "run " << run << ": peak RSS " << r.peak_rss_kb;
    if (r.exit_code == 0) {
      ++ok;
      continue;
    }
    EXPECT_EQ(r.exit_code, 1) << all;
    ++refused;
    EXPECT_NE(all.find(target), std::string::npos) << "the failure names the file: " << all;
    bool named = false;
    for (const std::string& reason : reasons)
      named = named || all.find(reason) != std::string::npos;
    EXPECT_TRUE(named) << "run " << run << ": an unexpected reason:\n" << all;
  }
  stop = true;
  changer.join();
  std::printf("[ race ] %-28s %s: %d of %d runs with a result, %d refused cleanly\n",
              fs::path(target).filename().c_str(),
              change == Change::kRename ? "rename" : "in place", ok, kRuns, refused);
  return ok;
}

class InputRaces : public TempDirTest {};

#ifdef PCL_TERRAIN_TEXTON_TOOL
// A photo and a model the texton tool classifies it with, and a PNG that crashed VTK's reader.
struct TextonRace {
  std::string model, good, bad;
};

TextonRace textonInputs(const std::string& dir) {
  TextonRace t{dir + "/model.json", "", pngWithFilterByte5()};
  EXPECT_EQ(writeTinyTextonModel(dir + "/photos", t.model, 11), 0);
  t.good = readAll(dir + "/photos/a/0.png");
  return t;
}

TEST_F(InputRaces, TextonPhotoSwappedByRenameSixtyOfSixty) {
  const TextonRace t = textonInputs(path("texton"));
  const std::string target = path("race.png");
  std::ofstream(target, std::ios::binary) << t.good;
  raceSixtyRuns(toolPath("pcl_terrain_texton"), {"classify", "-m", t.model, target, "--json"},
                target, t.good, t.bad, Change::kRename, {"bad adaptive filter value"});
}

TEST_F(InputRaces, TextonPhotoRewrittenInPlaceSixtyOfSixty) {
  const TextonRace t = textonInputs(path("texton"));
  const std::string target = path("race.png");
  std::ofstream(target, std::ios::binary) << t.good;
  // A reader may see an empty file or either file's first half as well.
  raceSixtyRuns(toolPath("pcl_terrain_texton"), {"classify", "-m", t.model, target, "--json"},
                target, t.good, t.bad, Change::kInPlace,
                {"bad adaptive filter value", "empty", "ends early", "truncated", "CRC",
                 "not a PNG or JPEG", "Read Error", "too short"});
}
#endif

// A good PLY and one whose header claims four billion vertices (refused before any allocation).
TEST_F(InputRaces, PlyRewrittenInPlaceCannotBalloonSixtyOfSixty) {
  std::string good =
      "ply\nformat ascii 1.0\nelement vertex 400\nproperty float x\nproperty float "
      "y\nproperty float z\nend_header\n";
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j)
      good += std::to_string(1.0 + 0.05 * i) + " " + std::to_string(-0.5 + 0.05 * j) + " -0.75\n";
  const std::string lying =
      "ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\nproperty float x\nproperty "
      "float y\nproperty float z\nend_header\n" +
      std::string(12, '\0');
  const std::string target = path("race.ply");
  std::ofstream(target, std::ios::binary) << good;
  raceSixtyRuns(toolPath("pcl_terrain_classify"), {"--json", target}, target, good, lying,
                Change::kInPlace,
                {"(limit 200000000)", "empty file", "end_header", "truncated", "corrupt"});
}

}  // namespace input_races_test
