// kill -9 during a tool's long writes (issue 15): whenever the kill lands, the destination holds
// either the old complete file or a new complete one, never a torn one; and the temporaries a
// killed writer leaves are gone after the next run that writes there.
#include "tool_runner.h"

#include <pcl_terrain/common/cloud_io.h>

#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

using namespace pcl_terrain;
using namespace pcl_terrain::test;
namespace fs = std::filesystem;

namespace kill_test {

// Starts tool args... with stdout and stderr to /dev/null; kills it with SIGKILL after delay_ms
// (if it is still running) and reaps it. Returns true if the kill landed before the tool ended.
bool runAndKill(const std::string& tool, const std::vector<std::string>& args, int delay_ms) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::vector<char*> argv{const_cast<char*>(tool.c_str())};
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    std::freopen("/dev/null", "w", stdout);
    std::freopen("/dev/null", "w", stderr);
    ::execv(tool.c_str(), argv.data());
    ::_exit(127);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
  const bool killed = ::kill(pid, SIGKILL) == 0;
  int status = 0;
  ::waitpid(pid, &status, 0);
  return killed && WIFSIGNALED(status);
}

// Files in dir other than the expected outputs (temporaries left behind).
std::vector<std::string> strays(const std::string& dir, const std::vector<std::string>& expected) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (std::find(expected.begin(), expected.end(), name) == expected.end()) out.push_back(name);
  }
  return out;
}

// A level floor of n points 0.5 m below the sensor, 1-5 m ahead: large enough that writing its
// labels takes a while.
void writeFloor(const std::string& path, int n) {
  pcl::PointCloud<pcl::PointXYZ> cloud;
  cloud.reserve(static_cast<std::size_t>(n));
  const int side = static_cast<int>(std::sqrt(n));
  for (int i = 0; i < side; ++i)
    for (int j = 0; j < side; ++j)
      cloud.push_back({1.0f + 4.0f * i / side, -2.0f + 4.0f * j / side, -0.5f});
  pcl::io::savePCDFileBinary(path, cloud);
}

TEST(KillDuringWrite, LabelsAreOldOrNewNeverTorn) {
  for (const std::string tool_name : {"pcl_terrain_classify", "pcl_terrain_ground"}) {
    const std::string tool = toolPath(tool_name);
    if (tool.empty()) continue;
    const std::string dir = makeTempDir("kill");
    const std::string input = dir + "/floor.pcd";
    writeFloor(input, 1'500'000);
    const std::string out = dir + "/labels";
    const std::vector<std::string> args = {input, "--labels", out};
    // The old file: one complete run.
    ASSERT_EQ(runTool(tool, args, {}).exit_code, 0) << tool_name;
    const std::string labels = out + "/floor.labels.pcd";
    const auto old_size = fs::file_size(labels);
    int kills = 0;
    for (int delay : {40, 80, 120, 160, 200, 240, 280, 320, 360, 400, 450, 500}) {
      kills += runAndKill(tool, args, delay);
      ASSERT_TRUE(fs::exists(labels))
          << tool_name << ": the old labels vanished (kill after " << delay << " ms)";
      EXPECT_EQ(fs::file_size(labels), old_size)
          << tool_name << ": a torn labels file (kill after " << delay << " ms)";
      pcl::PCLPointCloud2 blob;
      EXPECT_EQ(pcl::io::loadPCDFile(labels, blob), 0) << tool_name;
      EXPECT_EQ(std::uint64_t{blob.width} * blob.height, 1224u * 1224u) << tool_name;
    }
    EXPECT_GT(kills, 0) << tool_name
                        << ": every run ended before its kill; the test proved nothing";
    // The next complete run removes the temporaries the killed writers left.
    ASSERT_EQ(runTool(tool, args, {}).exit_code, 0);
    EXPECT_EQ(strays(out, {"floor.labels.pcd"}), std::vector<std::string>{}) << tool_name;
    fs::remove_all(dir);
  }
}

TEST(KillDuringWrite, SimulatedSnapshotIsOldOrNew) {
  const std::string tool = toolPath("pcl_terrain_simulate");
  if (tool.empty()) GTEST_SKIP() << "pcl_terrain_simulate is not built";
  const std::string dir = makeTempDir("kill_sim");
  const std::vector<std::string> args = {"--scene", "lab_floor", "--sensor",
                                         "lidar64", "-o",        dir + "/snap.pcd"};
  ASSERT_EQ(runTool(tool, args, {}).exit_code, 0);
  const auto old_size = fs::file_size(dir + "/snap.pcd");
  int kills = 0;
  for (int delay : {20, 60, 100, 140, 180, 220, 260, 300}) {
    kills += runAndKill(tool, args, delay);
    ASSERT_TRUE(fs::exists(dir + "/snap.pcd"));
    EXPECT_EQ(fs::file_size(dir + "/snap.pcd"), old_size) << "kill after " << delay << " ms";
    EXPECT_TRUE(fs::exists(dir + "/snap.json"));
    std::ifstream sidecar(dir + "/snap.json");
    EXPECT_NO_THROW(nlohmann::json::parse(sidecar))
        << "a torn sidecar (kill after " << delay << " ms)";
  }
  EXPECT_GT(kills, 0) << "every run ended before its kill; the test proved nothing";
  fs::remove_all(dir);
}

}  // namespace kill_test
