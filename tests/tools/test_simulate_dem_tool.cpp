// pcl_terrain_simulate --dem and pcl_terrain_eval's DEM table end to end (docs/DEM.md).
#include "common/io_test_utils.h"
#include "support/temp_dir_test.h"
#include "tool_runner.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>
#include "support/test_files.h"

// Named, not anonymous: the unity build puts this file beside test_simulate_eval_tools.cpp.
namespace dem_tool_test {

namespace fs = std::filesystem;
using pcl_terrain::test::runTool;
using pcl_terrain::test::ToolRun;
using pcl_terrain::test::words;

const std::string kSim = pcl_terrain::test::toolPath("pcl_terrain_simulate");
const std::string kEval = pcl_terrain::test::toolPath("pcl_terrain_eval");

// Each test's own directory, removed afterwards (tests/support).
class SimulateDem : public pcl_terrain::test::TempDirTest {};

ToolRun run(const std::string& tool, const std::string& args) {
  return runTool(tool, words(args));
}

// A rows x cols float32 grid as NumPy writes it, every height h.
fs::path writeGrid(const fs::path& path, int rows, int cols, float h) {
  const std::vector<float> v(static_cast<std::size_t>(rows) * cols, h);
  std::ofstream(path, std::ios::binary) << pcl_terrain_test::npyFile(
      "<f4", "(" + std::to_string(rows) + ", " + std::to_string(cols) + ")",
      pcl_terrain_test::bytesOf(v));
  return path;
}

std::vector<nlohmann::json> readLines(const fs::path& path) {
  std::ifstream in(path);
  std::vector<nlohmann::json> out;
  for (std::string line; std::getline(in, line);) out.push_back(nlohmann::json::parse(line));
  return out;
}

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST_F(SimulateDem, FlatDemGivesFloorTruthAndTheSameBytesForASeed) {
  const fs::path d = dir_;
  const fs::path dem = writeGrid(d / "flat.npy", 201, 201, 1.5f);  // 20 m x 20 m at 0.1 m
  const std::string args = dem.string() + " --dem-resolution 0.1 --snapshots 6 --seed 3 -q -o ";
  const ToolRun a = run(kSim, "--dem " + args + (d / "a").string());
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const ToolRun b = run(kSim, "--dem " + args + (d / "b").string());
  ASSERT_EQ(b.exit_code, 0) << b.err;
  const auto lines = readLines(d / "a" / "manifest.jsonl");
  ASSERT_EQ(lines.size(), 6u);
  EXPECT_EQ(slurp(d / "a" / "manifest.jsonl"), slurp(d / "b" / "manifest.jsonl"));
  for (const auto& l : lines) {
    EXPECT_EQ(l["dataset"], "dem");
    EXPECT_EQ(l["scene"], "dem");
    EXPECT_EQ(l["tag"], "floor");
    EXPECT_EQ(l["class"], "floor");
    EXPECT_EQ(l["passable"], true);
    EXPECT_EQ(l["sensor"], "usarsim_tof");  // the seed's ToF and mount by default
    EXPECT_DOUBLE_EQ(l["sensor_height_m"].get<double>(), 0.45);
    EXPECT_NEAR(l["pitch_deg"].get<double>(), 2.0, 1e-9);
    EXPECT_GT(l["points"].get<int>(), 500);
    const std::string f = l["file"];
    EXPECT_EQ(slurp(d / "a" / f), slurp(d / "b" / f)) << f;
  }
  // Another seed, other poses.
  const ToolRun c =
      run(kSim, "--dem " + dem.string() + " --dem-resolution 0.1 --snapshots 6 --seed 4 -q -o " +
                    (d / "c").string());
  ASSERT_EQ(c.exit_code, 0) << c.err;
  EXPECT_NE(slurp(d / "a" / "manifest.jsonl"), slurp(d / "c" / "manifest.jsonl"));

  // The evaluation's dem list: 3 resolutions x 3 presets + RANSAC, each over the 6 snapshots.
  const ToolRun e = run(kEval, (d / "a" / "manifest.jsonl").string() + " --run --json-file " +
                                   (d / "report.json").string());
  ASSERT_EQ(e.exit_code, 0) << e.err;
  EXPECT_NE(e.out.find("DEM snapshots"), std::string::npos);
  std::ifstream rin(d / "report.json");
  const auto report = nlohmann::json::parse(rin);
  ASSERT_TRUE(report.contains("dem"));
  ASSERT_EQ(report["dem"].size(), 10u);
  bool seen = false;
  for (const auto& en : report["dem"]) {
    EXPECT_EQ(en["snapshots"], 6);
    EXPECT_EQ(en["per_kind"]["floor"]["evaluated"], en["evaluated"]);
    EXPECT_LE(en["ci95"][0].get<double>(), en["drivability_accuracy"].get<double>());
    EXPECT_GE(en["ci95"][1].get<double>(), en["drivability_accuracy"].get<double>());
    if (en["method"] == "hough@9" && en["preset"] == "planetary") {
      seen = true;
      EXPECT_DOUBLE_EQ(en["drivability_accuracy"].get<double>(), 1.0);  // a plane is floor
    }
  }
  EXPECT_TRUE(seen);
}

TEST_F(SimulateDem, BadDemsExitOneNamingTheFileAndTheReason) {
  const fs::path d = dir_;
  const fs::path empty =
      writeGrid(d / "nodata.npy", 50, 50, std::numeric_limits<float>::quiet_NaN());
  ToolRun r =
      run(kSim, "--dem " + empty.string() + " --dem-resolution 0.1 -o " + (d / "o").string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(empty.string()), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("nodata everywhere"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d / "o" / "manifest.jsonl"));
  const fs::path flat = writeGrid(d / "flat.npy", 50, 50, 0.f);
  r = run(kSim, "--dem " + flat.string() + " -o " + (d / "o").string());  // no resolution
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--dem-resolution"), std::string::npos) << r.err;
  r = run(kSim, "--dem " + flat.string() + " --dem-resolution 0.1 -o " + (d / "o").string());
  EXPECT_EQ(r.exit_code, 1);  // 5 m across: too small for the robot's 3 m reach
  EXPECT_NE(r.err.find("smaller than the robot's reach"), std::string::npos) << r.err;
  r = run(kSim, "--dem " + flat.string() + " --dem-resolution 0.1 --max-incline 95 -o " +
                    (d / "o").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("max incline"), std::string::npos) << r.err;
  r = run(kSim, "--dem " + flat.string() + " --dem-resolution 0.1");
  EXPECT_EQ(r.exit_code, 2);
}

TEST_F(SimulateDem, ErcMarsyardGeoTiffWhenThereAndReadable) {
  const fs::path tif = pcl_terrain::test::sharedDataPath(  // read in place, never copied
      "terrain/erc_marsyard2021_dem/marsyard_terrain_hm.tif");
  if (!fs::exists(tif)) GTEST_SKIP() << "no " << tif;
  if (run(kSim, "--help").out.find("read through GDAL") == std::string::npos)
    GTEST_SKIP() << "built without GDAL";
  const fs::path d = dir_;
  const ToolRun r =
      run(kSim, "--dem " + tif.string() + " --snapshots 8 --seed 11 -q -o " + d.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto lines = readLines(d / "manifest.jsonl");
  ASSERT_EQ(lines.size(), 8u);
  std::ifstream side(d / fs::path(lines[0]["file"].get<std::string>()).replace_extension(".json"));
  const auto meta = nlohmann::json::parse(side);
  EXPECT_NEAR(meta["dem"]["resolution_m"].get<double>(), 0.094, 1e-9);
  // The pose lies on the yard: x -23.5 .. 23.5 m, y -25.5 .. 21.5 m, height -1 .. 5.6 m.
  EXPECT_GT(meta["pose"]["x_m"].get<double>(), -23.5);
  EXPECT_LT(meta["pose"]["x_m"].get<double>(), 23.5);
  EXPECT_GT(meta["pose"]["y_m"].get<double>(), -25.5);
  EXPECT_LT(meta["pose"]["y_m"].get<double>(), 21.5);
  EXPECT_GT(meta["pose"]["z_m"].get<double>(), -1.0);
  EXPECT_LT(meta["pose"]["z_m"].get<double>(), 5.6);
}

}  // namespace dem_tool_test
