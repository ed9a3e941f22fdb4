// pcl_terrain_classify as a user runs it: samples, every kind of bad input, batches.
#include "tool_runner.h"

#include <pcl_terrain/common/cloud_io.h>

#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>

using namespace pcl_terrain::test;
namespace fs = std::filesystem;
using nlohmann::json;

namespace {
const std::string kTool = toolPath("pcl_terrain_classify");

std::string samplesDir() {
  const char* src = std::getenv("PCL_TERRAIN_SOURCE_DIR");
  return std::string(src ? src : ".") + "/samples/classify";
}

// The samples' sensor: 0.5 m up, pitched 20 deg down (tests/support/make_classify_samples.cpp).
std::vector<std::string> sampleArgs(const std::vector<std::string>& more) {
  return concat({"--json", "--sensor-height", "0.5", "--sensor-pitch", "20"}, more);
}

class ClassifyToolBadInput : public TempDirTest {
 protected:
  // Runs the tool on one bad file plus the floor sample; asserts the bad one is an error whose
  // reason contains `reason`, and that the good one was still classified.
  void expectError(const std::string& file, const std::string& reason) {
    const ToolRun run = runTool(kTool, sampleArgs({file, samplesDir() + "/floor.pcd"}));
    EXPECT_EQ(run.exit_code, 1) << run.err;
    const auto lines = run.jsonLines();
    ASSERT_EQ(lines.size(), 2u) << run.out;
    EXPECT_EQ(lines[0]["file"], file);
    EXPECT_EQ(lines[0]["status"], "error");
    EXPECT_NE(lines[0]["error"].get<std::string>().find(reason), std::string::npos)
        << lines[0].dump();
    EXPECT_EQ(lines[1]["status"], "ok");
    EXPECT_EQ(lines[1]["class"], "floor");
  }
};

TEST(ClassifyTool, SamplesAreClassifiedAsTheirNames) {
  const ToolRun run = runTool(kTool, sampleArgs({samplesDir()}));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto lines = run.jsonLines();
  ASSERT_EQ(lines.size(), 5u);
  // Truth from the generator's geometry: canyon is 0.3 m deep (> 0.2 m), the obstacle a wall at 0.8
  // m.
  const std::map<std::string, bool> passable = {
      {"canyon", false}, {"floor", true}, {"obstacle", false}, {"plateau", true}, {"ramp", true}};
  std::vector<std::string> order;
  for (const auto& j : lines) {
    const std::string name = fs::path(j["file"].get<std::string>()).stem().string();
    order.push_back(name);
    EXPECT_EQ(j["status"], "ok");
    EXPECT_EQ(j["class"], name);
    EXPECT_EQ(j["passable"].get<bool>(), passable.at(name)) << name;
    for (const char* key : {"plane", "floor_hits", "max_hits", "peak_bins", "points", "time_ms"})
      EXPECT_TRUE(j.contains(key)) << key;
    EXPECT_EQ(j["plane"]["coefficients"].size(), 4u);
  }
  EXPECT_EQ(order, (std::vector<std::string>{"canyon", "floor", "obstacle", "plateau", "ramp"}));
  const auto& floor = lines[1];
  EXPECT_NEAR(floor["plane"]["d_m"].get<double>(), -0.5, 0.01);
  EXPECT_NEAR(floor["plane"]["rho_x_deg"].get<double>(), 0.0, 0.5);
  const auto& ramp = lines[4];
  EXPECT_NEAR(ramp["plane"]["rho_x_deg"].get<double>(), -18.0, 0.5);  // rising ahead
}

TEST(ClassifyTool, ReadableLineNamesClassAndTiming) {
  const ToolRun run = runTool(kTool, {"--sensor-pitch", "20", samplesDir() + "/ramp.pcd"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  ASSERT_EQ(run.outLines().size(), 1u);
  const std::string line = run.outLines()[0];
  EXPECT_NE(line.find("ramp.pcd: ramp, passable, plane rho_x -18.0 deg"), std::string::npos)
      << line;
  EXPECT_NE(line.find("[done, "), std::string::npos) << line;
}

TEST(ClassifyTool, ThreadsGiveIdenticalResultsInInputOrder) {
  auto strip = [](std::vector<json> v) {
    for (auto& j : v) j.erase("time_ms");
    return v;
  };
  const auto one = strip(runTool(kTool, sampleArgs({samplesDir(), "--threads", "1"})).jsonLines());
  const auto four = strip(runTool(kTool, sampleArgs({samplesDir(), "--threads", "4"})).jsonLines());
  ASSERT_EQ(one.size(), 5u);
  EXPECT_EQ(one, four);
}

TEST(ClassifyTool, ShardsPartitionTheInputs) {
  std::vector<std::string> files;
  for (int k = 0; k < 2; ++k) {
    const auto lines =
        runTool(kTool, sampleArgs({samplesDir(), "--shard", std::to_string(k) + "/2"})).jsonLines();
    for (const auto& j : lines)
      files.push_back(fs::path(j["file"].get<std::string>()).stem().string());
  }
  std::sort(files.begin(), files.end());
  EXPECT_EQ(files, (std::vector<std::string>{"canyon", "floor", "obstacle", "plateau", "ramp"}));
  // shard 0/2 takes inputs 0, 2, 4 of the sorted list
  const auto first = runTool(kTool, sampleArgs({samplesDir(), "--shard", "0/2"})).jsonLines();
  ASSERT_EQ(first.size(), 3u);
  EXPECT_EQ(fs::path(first[1]["file"].get<std::string>()).stem(), "obstacle");
}

TEST(ClassifyTool, LabelsMarkTheDrivablePlane) {
  const std::string out = makeTempDir("labels");
  const ToolRun run = runTool(kTool, sampleArgs({samplesDir() + "/floor.pcd",
                                                 samplesDir() + "/obstacle.pcd", "--labels", out}));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto lines = run.jsonLines();
  ASSERT_EQ(lines.size(), 2u);
  pcl::PointCloud<pcl::PointXYZL> floor, obstacle;
  ASSERT_EQ(pcl::io::loadPCDFile(out + "/floor.labels.pcd", floor), 0);
  ASSERT_EQ(pcl::io::loadPCDFile(out + "/obstacle.labels.pcd", obstacle), 0);
  EXPECT_EQ(floor.width, 176u);
  EXPECT_EQ(floor.height, 144u);
  std::size_t drivable = 0, finite = 0;
  for (const auto& p : floor) {
    drivable += p.label == 1;
    finite += std::isfinite(p.z);
    if (p.label == 1) {
      EXPECT_TRUE(std::isfinite(p.z));
    }
  }
  EXPECT_EQ(drivable, lines[0]["drivable_points"].get<std::size_t>());
  EXPECT_GT(drivable, finite * 98 / 100);  // a clean floor: (almost) every valid pixel
  for (const auto& p : obstacle) EXPECT_EQ(p.label, 0u);  // not passable: nothing drivable
  EXPECT_EQ(lines[1]["drivable_points"].get<std::size_t>(), 0u);
  fs::remove_all(out);
}

TEST(ClassifyTool, SplitWritesGroundAndTheRest) {
  const std::string out = makeTempDir("split");
  const ToolRun run = runTool(kTool, sampleArgs({samplesDir() + "/ramp.pcd", "--split", out}));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto lines = run.jsonLines();
  ASSERT_EQ(lines.size(), 1u);
  pcl::PointCloud<pcl::PointXYZ> ground, rest, all;
  // The library's reader, not pcl::io::loadPCDFile: PCL's binds a reference to point 0 of an empty
  // cloud (UBSan stops there) when a file holds no point, as the non-ground file of this frame
  // does.
  std::string error;
  ASSERT_TRUE(pcl_terrain::io::loadCloud(out + "/ramp.ground.pcd", ground, error)) << error;
  ASSERT_TRUE(pcl_terrain::io::loadCloud(out + "/ramp.nonground.pcd", rest, error)) << error;
  ASSERT_TRUE(pcl_terrain::io::loadCloud(samplesDir() + "/ramp.pcd", all, error)) << error;
  EXPECT_EQ(ground.size(), lines[0]["drivable_points"].get<std::size_t>());
  const auto finite = std::count_if(all.begin(), all.end(),
                                    [](const pcl::PointXYZ& p) { return std::isfinite(p.z); });
  EXPECT_EQ(ground.size() + rest.size(),
            static_cast<std::size_t>(finite));  // every finite point, once
  EXPECT_GT(ground.size(), 0u);
  EXPECT_EQ(lines[0]["outputs"],
            json::array({out + "/ramp.ground.pcd", out + "/ramp.nonground.pcd"}));
  fs::remove_all(out);
}

TEST(ClassifyTool, InlierDistanceIsTheLabelsBand) {
  // The band reaches the tool: a narrower one labels fewer points of a noisy frame (it was once
  // parsed and then ignored, so every band gave the 0.1 m labels).
  const ToolRun narrow =
      runTool(kTool, sampleArgs({samplesDir() + "/floor.pcd", "--inlier-distance", "0.0005"}));
  const ToolRun wide =
      runTool(kTool, sampleArgs({samplesDir() + "/floor.pcd", "--inlier-distance", "0.1"}));
  const std::size_t n = narrow.jsonLines().at(0)["drivable_points"],
                    w = wide.jsonLines().at(0)["drivable_points"];
  EXPECT_LT(n, w) << "0.5 mm keeps fewer floor points than 0.1 m";
  EXPECT_GT(w, 20000u);
}

TEST(ClassifyTool, InputsWithTheSameNameGetTheirOwnLabels) {
  const std::string dir = makeTempDir("same_name"), out = makeTempDir("same_name_out");
  fs::create_directories(dir + "/a");
  fs::create_directories(dir + "/b");
  fs::copy_file(samplesDir() + "/floor.pcd", dir + "/a/scan.pcd");
  fs::copy_file(samplesDir() + "/obstacle.pcd", dir + "/b/scan.pcd");
  const ToolRun run =
      runTool(kTool, sampleArgs({dir + "/a/scan.pcd", dir + "/b/scan.pcd", "--labels", out}));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto lines = run.jsonLines();
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0]["outputs"], json::array({out + "/scan.labels.pcd"}));
  EXPECT_EQ(lines[1]["outputs"], json::array({out + "/scan_2.labels.pcd"}));
  pcl::PointCloud<pcl::PointXYZL> first;
  ASSERT_EQ(pcl::io::loadPCDFile(out + "/scan.labels.pcd", first), 0);
  std::size_t drivable = 0;
  for (const auto& p : first) drivable += p.label == 1;
  EXPECT_EQ(drivable,
            lines[0]["drivable_points"].get<std::size_t>());  // the floor's, not overwritten
  fs::remove_all(dir);
  fs::remove_all(out);
}

TEST(ClassifyTool, OtherFormatsAndRoi) {
  const std::string dir = makeTempDir("formats");
  // A KITTI .bin and a .npy floor, 0.5 m below the sensor, on a 2 cm grid from 1 to 3 m ahead.
  std::string bin;
  std::vector<float> xyz;
  for (int i = 0; i < 100; ++i)
    for (int j = 0; j < 50; ++j) {
      const float p[4] = {1.f + 0.02f * i, -0.5f + 0.02f * j, -0.5f, 0.f};
      bin.append(reinterpret_cast<const char*>(p), sizeof(p));
      xyz.insert(xyz.end(), p, p + 3);
    }
  writeBytes(dir + "/floor.bin", bin);
  std::string header = "{'descr': '<f4', 'fortran_order': False, 'shape': (5000, 3), }";
  header.resize(118, ' ');
  header += '\n';
  std::string npy =
      std::string("\x93NUMPY\x01\x00", 8) + char(header.size() & 0xff) + char(header.size() >> 8);
  npy += header;
  npy.append(reinterpret_cast<const char*>(xyz.data()), xyz.size() * sizeof(float));
  writeBytes(dir + "/floor.npy", npy);
  const ToolRun run = runTool(kTool, {"--json", dir});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto lines = run.jsonLines();
  ASSERT_EQ(lines.size(), 2u);
  for (const auto& j : lines) {
    EXPECT_EQ(j["class"], "floor") << j.dump();
    EXPECT_EQ(j["points"], 5000);
  }
  // --roi keeps x in [1, 2] m: half the grid.
  const auto cropped =
      runTool(kTool, {"--json", "--roi", "1,1.99,-1,1", dir + "/floor.bin"}).jsonLines();
  ASSERT_EQ(cropped.size(), 1u);
  EXPECT_EQ(cropped[0]["points"], 2500);
  fs::remove_all(dir);
}

TEST_F(ClassifyToolBadInput, MissingFile) {
  expectError(path("nope.pcd"), "no such file");
}

TEST_F(ClassifyToolBadInput, RandomBytes) {
  std::string junk;
  for (int i = 0; i < 4096; ++i) junk += static_cast<char>((i * 7919) & 0xff);
  writeBytes(path("junk.pcd"), junk);
  expectError(path("junk.pcd"), "PCD");
}

TEST_F(ClassifyToolBadInput, EmptyFile) {
  writeBytes(path("empty.pcd"), "");
  expectError(path("empty.pcd"), "empty");
}

TEST_F(ClassifyToolBadInput, TruncatedBinaryPcd) {
  pcl::PointCloud<pcl::PointXYZ> cloud;
  for (int i = 0; i < 1000; ++i) cloud.push_back(pcl::PointXYZ(1.f, 0.001f * i, -0.5f));
  pcl::io::savePCDFileBinary(path("full.pcd"), cloud);
  writeTruncatedCopy(path("full.pcd"), path("cut.pcd"), 0.5);
  expectError(path("cut.pcd"), "truncated");
}

TEST_F(ClassifyToolBadInput, NoXyzFields) {
  writeBytes(
      path("abc.pcd"),
      "# .PCD v0.7\nVERSION 0.7\nFIELDS a b c\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 2\n"
      "HEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\nDATA ascii\n1 2 3\n4 5 6\n");
  expectError(path("abc.pcd"), "no x/y/z");
}

TEST_F(ClassifyToolBadInput, HeaderClaimingABillionPoints) {
  std::string f =
      "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
      "WIDTH 1000000000\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 1000000000\nDATA binary\n";
  f += std::string(1024, '\0');
  writeBytes(path("huge.pcd"), f);
  expectError(path("huge.pcd"), "");  // any clear error, quickly (the runner times out at 60 s)
}

TEST_F(ClassifyToolBadInput, EmptyCloud) {
  writeBytes(
      path("none.pcd"),
      "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 0\n"
      "HEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 0\nDATA ascii\n");
  expectError(path("none.pcd"), "empty cloud");
}

TEST_F(ClassifyToolBadInput, AllNaNCloud) {
  pcl::PointCloud<pcl::PointXYZ> cloud(10, 10, pcl::PointXYZ(NAN, NAN, NAN));
  cloud.is_dense = false;
  pcl::io::savePCDFileBinary(path("nan.pcd"), cloud);
  // A blinded sensor: insufficient data like in every tool (issue 30), not a bad file.
  const ToolRun run = runTool(kTool, sampleArgs({path("nan.pcd")}));
  EXPECT_EQ(run.exit_code, 0) << run.err;
  const auto lines = run.jsonLines();
  ASSERT_EQ(lines.size(), 1u) << run.out;
  EXPECT_EQ(lines[0]["status"], "insufficient_data");
  EXPECT_EQ(lines[0]["error"], "insufficient data: no finite point (all 100 are no-returns)");
}

TEST_F(ClassifyToolBadInput, AbsurdCoordinates) {
  pcl::PointCloud<pcl::PointXYZ> cloud;
  for (int i = 0; i < 200; ++i) cloud.push_back(pcl::PointXYZ(1.f, 0.01f * i, -0.5f));
  cloud.push_back(pcl::PointXYZ(3e7f, 0.f, 0.f));
  pcl::io::savePCDFileBinary(path("far.pcd"), cloud);
  expectError(path("far.pcd"), "absurd");
}

TEST(ClassifyTool, UsageErrorsExitWith2) {
  const std::string floor = samplesDir() + "/floor.pcd";
  for (const auto& args : std::vector<std::vector<std::string>>{{"--tm", "abc", floor},
                                                                {"--roi", "1,2", floor},
                                                                {"--roi", "3,2,0,1", floor},
                                                                {"--angle-resolution", "0", floor},
                                                                {"--rho-x-range", "10,-10", floor},
                                                                {"--preset", "moon", floor},
                                                                {"--shard", "3/2", floor},
                                                                {"--no-such-option", floor},
                                                                {}}) {
    const ToolRun run = runTool(kTool, args);
    EXPECT_EQ(run.exit_code, 2) << (args.empty() ? "(no args)" : args[0]) << ": " << run.err;
    EXPECT_FALSE(run.err.empty());
  }
  const ToolRun help = runTool(kTool, {"--help"});
  EXPECT_EQ(help.exit_code, 0);
  for (const char* opt : {"--preset",       "--angle-resolution",
                          "--rho-x-range",  "--rho-y-range",
                          "--d-min",        "--d-max",
                          "--d-resolution", "--tm",
                          "--th",           "--tn",
                          "--tp",           "--max-step",
                          "--max-incline",  "--sensor-height",
                          "--sensor-pitch", "--sensor-roll",
                          "--json",         "--labels",
                          "--threads",      "--shard",
                          "--roi"})
    EXPECT_NE(help.out.find(opt), std::string::npos) << opt;
}

}  // namespace
