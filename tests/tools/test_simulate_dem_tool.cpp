// pcl_terrain_simulate --dem and pcl_terrain_eval's DEM table end to end (docs/DEM.md).
#include "common/io_test_utils.h"
#include "support/temp_dir_test.h"
#include "tool_runner.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <random>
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

// A robot-frame snapshot on a 5 cm grid over x 0.8 .. 6 m, |y| <= 2 m: height(x, y) [m] plus
// Gaussian noise of 1 cm (fixed seed); points where height is NaN are left out (unseen ground).
void writeSnapshot(const fs::path& path, const std::function<double(double, double)>& height,
                   unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> noise(0.0f, 0.01f);
  pcl::PointCloud<pcl::PointXYZ> cloud;
  for (int i = 0; i <= 104; ++i)
    for (int j = -40; j <= 40; ++j) {
      const double x = 0.8 + 0.05 * i, y = 0.05 * j, z = height(x, y);
      if (std::isnan(z)) continue;
      cloud.push_back(pcl::PointXYZ(static_cast<float>(x), static_cast<float>(y),
                                    static_cast<float>(z) + noise(rng)));
    }
  ASSERT_EQ(pcl::io::savePCDFileBinary(path.string(), cloud), 0);
}

// One manifest line of a DEM snapshot in the robot frame with its truth.
std::string demLine(const std::string& file, const std::string& kind, const std::string& cls,
                    bool passable) {
  nlohmann::json l = {{"class", cls},
                      {"dataset", "dem"},
                      {"file", file},
                      {"frame", "robot"},
                      {"passable", passable},
                      {"pitch_deg", 2.0},
                      {"roll_deg", 0.0},
                      {"yaw_deg", 0.0},
                      {"scene", "dem"},
                      {"sensor", "usarsim_tof"},
                      {"sensor_forward_m", 0.0},
                      {"sensor_height_m", 0.45},
                      {"tag", kind},
                      {"valid", true},
                      {"seed", 1},
                      {"sunlight", 0.0},
                      {"points", 1}};
  return l.dump() + "\n";
}

// file -> method -> {status, class, passable} from pcl_terrain_eval --csv.
std::map<std::string, std::map<std::string, std::vector<std::string>>> readCsv(
    const fs::path& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // header: file,...,truth_passable,method,status,class,passable,...
  std::map<std::string, std::map<std::string, std::vector<std::string>>> out;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::string cell;
    bool quoted = false;
    for (char c : line) {
      if (c == '"')
        quoted = !quoted;
      else if (c == ',' && !quoted) {
        f.push_back(cell);
        cell.clear();
      } else {
        cell += c;
      }
    }
    f.push_back(cell);
    if (f.size() > 11) out[f[0]][f[8]] = {f[9], f[10], f[11]};
  }
  return out;
}

// --corridor (docs/DEM.md, "Choosing on fresh seeds"): the classifier and the plane check judge
// the points of the corridor ahead, as the DEM truth does, not the whole view.
TEST_F(SimulateDem, CorridorJudgesTheGroundAheadNotTheWholeView) {
  const fs::path d = dir_;
  fs::create_directories(d / "dem");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double t15 = std::tan(15.0 * M_PI / 180), t40 = std::tan(40.0 * M_PI / 180);
  // A rough rock, 0.4 .. 0.8 m high (no plane within the obstacle check's terrain rms).
  const auto rock = [](double x, double y) {
    return 0.6 + 0.2 * std::sin(20 * x) * std::sin(20 * y);
  };
  // Rock left of the corridor over a third of the view; the corridor itself is flat.
  writeSnapshot(
      d / "dem" / "side_rock.pcd",
      [&](double x, double y) { return (x > 1.2 && x < 4.0 && y > 0.5) ? rock(x, y) : 0.0; }, 1);
  // Rock across the corridor at x 1.6 .. 2.6 m: 6 % of the view within 4 m, half the corridor.
  writeSnapshot(
      d / "dem" / "block.pcd",
      [&](double x, double y) {
        return (x > 1.6 && x < 2.6 && std::abs(y) < 0.4) ? rock(x, y) : 0.0;
      },
      2);
  // Ramps rising along x from the robot's ground: 15 deg (passable) and 40 deg (not).
  writeSnapshot(
      d / "dem" / "ramp15.pcd", [&](double x, double) { return t15 * (x - 0.8); }, 3);
  writeSnapshot(
      d / "dem" / "ramp40.pcd", [&](double x, double) { return t40 * (x - 0.8); }, 4);
  // The corridor out of sight (a dip ahead): ground only beyond 3.5 m.
  writeSnapshot(
      d / "dem" / "unseen.pcd", [&](double x, double) { return x < 3.5 ? nan : 0.0; }, 5);
  std::ofstream(d / "manifest.jsonl") << demLine("dem/side_rock.pcd", "floor", "floor", true)
                                      << demLine("dem/block.pcd", "obstacle", "obstacle", false)
                                      << demLine("dem/ramp15.pcd", "ramp", "ramp", true)
                                      << demLine("dem/ramp40.pcd", "ramp", "ramp", false)
                                      << demLine("dem/unseen.pcd", "floor", "floor", true);
  const std::string m = (d / "manifest.jsonl").string();
  const ToolRun whole = run(kEval, m + " --run --preset extended --csv " + (d / "w.csv").string());
  ASSERT_EQ(whole.exit_code, 0) << whole.err;
  const ToolRun crop =
      run(kEval, m + " --run --preset extended --corridor 1,3,0.3 --csv " + (d / "c.csv").string() +
                     " --json-file " + (d / "c.json").string());
  ASSERT_EQ(crop.exit_code, 0) << crop.err;
  const ToolRun fallback =
      run(kEval, m + " --run --preset extended --corridor 1,3,0.3 --corridor-fallback --csv " +
                     (d / "f.csv").string() + " --json-file " + (d / "f.json").string());
  ASSERT_EQ(fallback.exit_code, 0) << fallback.err;
  const auto w = readCsv(d / "w.csv"), c = readCsv(d / "c.csv"), f = readCsv(d / "f.csv");
  using V = std::vector<std::string>;
  // The whole view: the rock beside the corridor makes the flat corridor an obstacle, and the
  // rock in it is outvoted by the floor around.
  EXPECT_EQ(w.at("dem/side_rock.pcd").at("hough@9"), (V{"ok", "obstacle", "0"}));
  EXPECT_EQ(w.at("dem/block.pcd").at("hough@9"), (V{"ok", "floor", "1"}));
  // The corridor: what the truth says.
  EXPECT_EQ(c.at("dem/side_rock.pcd").at("hough@9"), (V{"ok", "floor", "1"}));
  EXPECT_EQ(c.at("dem/block.pcd").at("hough@9"), (V{"ok", "obstacle", "0"}));
  EXPECT_EQ(c.at("dem/ramp15.pcd").at("hough@9"), (V{"ok", "ramp", "1"}));
  EXPECT_EQ(c.at("dem/ramp40.pcd").at("hough@9").at(2), "0");
  // The plane check on the same corridor.
  EXPECT_EQ(c.at("dem/side_rock.pcd").at("plane"), (V{"ok", "floor", "1"}));
  EXPECT_EQ(c.at("dem/block.pcd").at("plane"), (V{"ok", "obstacle", "0"}));
  EXPECT_EQ(c.at("dem/ramp15.pcd").at("plane"), (V{"ok", "ramp", "1"}));
  EXPECT_EQ(c.at("dem/ramp40.pcd").at("plane"), (V{"ok", "ramp", "0"}));
  // No point in the corridor: excluded, unless the fallback judges the whole view (flat: floor).
  EXPECT_EQ(c.at("dem/unseen.pcd").at("hough@9").at(0), "insufficient_data");
  EXPECT_EQ(c.at("dem/unseen.pcd").at("plane").at(0), "insufficient_data");
  EXPECT_EQ(c.at("dem/unseen.pcd").at("ransac").at(0), "insufficient_data");
  EXPECT_EQ(f.at("dem/unseen.pcd").at("hough@9"), (V{"ok", "floor", "1"}));
  EXPECT_EQ(f.at("dem/unseen.pcd").at("ransac").at(2), "1");
  EXPECT_EQ(f.at("dem/unseen.pcd").at("plane").at(0), "insufficient_data");
  std::ifstream fin(d / "f.json");
  for (const auto& en : nlohmann::json::parse(fin)["dem"])  // every Hough row and RANSAC
    EXPECT_EQ(en["whole_view"], en["method"] == "plane" ? 0 : 1) << en["method"] << en["preset"];
  // The DEM table names the cropped presets and adds the plane check: 3 x 3 + RANSAC + plane.
  std::ifstream rin(d / "c.json");
  const auto report = nlohmann::json::parse(rin);
  ASSERT_EQ(report["dem"].size(), 11u);
  EXPECT_EQ(report["dem"][0]["preset"], "planetary+corridor");
  EXPECT_EQ(report["dem"][10]["method"], "plane");
  EXPECT_EQ(report["dem"][10]["evaluated"], 4);
  EXPECT_DOUBLE_EQ(report["dem"][10]["drivability_accuracy"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(report["dem"][10]["all_drivable"].get<double>(), 0.5);  // 2 of the 4 seen
  // Impossible corridors are usage errors.
  EXPECT_EQ(run(kEval, m + " --run --corridor 3,1,0.3").exit_code, 2);
  EXPECT_EQ(run(kEval, m + " --run --corridor 1,3,0").exit_code, 2);
  EXPECT_EQ(run(kEval, m + " --run --corridor-fallback").exit_code, 2);
}

// --pose-x-range: the spatial split of docs/DEM.md ("Choosing on fresh seeds"): every pose lies in
// the range, the whole DEM gives the same draws as before, an empty range is refused; the
// evaluation's --pose-x-range keeps the snapshots of a range.
TEST_F(SimulateDem, PoseXRangeDrawsPosesOnlyThere) {
  const fs::path d = dir_;
  const fs::path dem = writeGrid(d / "flat.npy", 201, 201, 0.f);  // x 0 .. 20 m at 0.1 m
  const std::string base = "--dem " + dem.string() + " --dem-resolution 0.1 --snapshots 12 -q ";
  ASSERT_EQ(run(kSim, base + "--seed 7 -o " + (d / "all").string()).exit_code, 0);
  ASSERT_EQ(
      run(kSim, base + "--seed 7 --pose-x-range -100,100 -o " + (d / "wide").string()).exit_code,
      0);
  EXPECT_EQ(slurp(d / "all" / "manifest.jsonl"), slurp(d / "wide" / "manifest.jsonl"));
  const ToolRun east = run(kSim, base + "--seed 7 --pose-x-range 12,15 -o " + (d / "e").string());
  ASSERT_EQ(east.exit_code, 0) << east.err;
  const auto lines = readLines(d / "e" / "manifest.jsonl");
  ASSERT_EQ(lines.size(), 12u);
  for (const auto& l : lines) {
    std::ifstream side(d / "e" / fs::path(l["file"].get<std::string>()).replace_extension(".json"));
    const double x = nlohmann::json::parse(side)["pose"]["x_m"].get<double>();
    EXPECT_GE(x, 12.0);
    EXPECT_LE(x, 15.0);
  }
  // pcl_terrain_eval --pose-x-range keeps the snapshots by the sidecar's pose.
  const std::string m = (d / "e" / "manifest.jsonl").string();
  const auto demSnapshots = [&](const std::string& range) -> int {
    const ToolRun e = run(kEval, m + " --run --no-baseline --angle-resolution 45 --pose-x-range " +
                                     range + " --json-file " + (d / "r.json").string());
    EXPECT_EQ(e.exit_code, 0) << e.err;
    std::ifstream rin(d / "r.json");
    const auto report = nlohmann::json::parse(rin);
    return report.contains("dem") ? report["dem"][0]["snapshots"].get<int>() : 0;
  };
  EXPECT_EQ(demSnapshots("12,15"), 12);
  EXPECT_EQ(demSnapshots("0,11.9"), 0);
  EXPECT_EQ(run(kEval, m + " --run --pose-x-range 3,1").exit_code, 2);
  // Beyond the robot's reach of the border (3.1 m): no room; MIN >= MAX: a usage error.
  const ToolRun none = run(kSim, base + "--pose-x-range 17.5,30 -o " + (d / "n").string());
  EXPECT_EQ(none.exit_code, 1);
  EXPECT_NE(none.err.find("--pose-x-range leaves no room"), std::string::npos) << none.err;
  EXPECT_EQ(run(kSim, base + "--pose-x-range 5,5 -o " + (d / "n").string()).exit_code, 2);
}

}  // namespace dem_tool_test
