// pcl_terrain_ground as a user runs it: records, label / split / grid files, threads, shards,
// sequences, georeferenced input, and every kind of bad input named with its reason.
#include "tool_runner.h"

#include <pcl/PCLPointCloud2.h>
#include <pcl/common/io.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <regex>

using namespace pcl_terrain::test;
namespace fs = std::filesystem;
using nlohmann::json;

// A named namespace around the whole file: test_tools is a unity build and its files share kTool
// etc.
namespace ground_tool_test {
const std::string kTool = PCL_TERRAIN_GROUND_TOOL;
constexpr float kHeight = 1.7f;  // sensor above the ground [m]

// A 32-beam spinning scan, organised 720 x 32 (beam rows), of level ground z = -kHeight with a wall
// across x = 12 m from y = -4 to 4 m and 3 m tall; shift (e.g. UTM) added to every point. label:
// 1 ground, 0 wall; rays that hit nothing within 60 m are NaN.
pcl::PointCloud<pcl::PointXYZL> syntheticScan(
    const Eigen::Vector3d& shift = Eigen::Vector3d::Zero()) {
  pcl::PointCloud<pcl::PointXYZL> cloud(720, 32);
  for (int row = 0; row < 32; ++row) {
    const double el = (-25.0 + 26.0 * row / 31.0) * M_PI / 180.0;
    for (int col = 0; col < 720; ++col) {
      const double az = -M_PI + 2.0 * M_PI * (col + 0.5) / 720.0;
      const Eigen::Vector3d d(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az),
                              std::sin(el));
      double t = std::numeric_limits<double>::infinity();
      std::uint32_t label = 0;
      if (d.z() < 0) {
        t = kHeight / -d.z();
        label = 1;
      }
      if (d.x() > 0) {  // the wall
        const double tw = 12.0 / d.x();
        const Eigen::Vector3d p = tw * d;
        if (tw < t && std::abs(p.y()) < 4.0 && p.z() > -kHeight && p.z() < 3.0 - kHeight) {
          t = tw;
          label = 0;
        }
      }
      pcl::PointXYZL& q = cloud.at(col, row);
      if (!(t < 60.0)) {
        q.x = q.y = q.z = NAN;
        q.label = 0;
        continue;
      }
      const Eigen::Vector3d p = t * d + shift;
      q.x = static_cast<float>(p.x());
      q.y = static_cast<float>(p.y());
      q.z = static_cast<float>(p.z());
      q.label = label;
    }
  }
  cloud.is_dense = false;
  return cloud;
}

std::string writeScan(const std::string& path,
                      const Eigen::Vector3d& shift = Eigen::Vector3d::Zero()) {
  pcl::PointCloud<pcl::PointXYZ> xyz;
  pcl::copyPointCloud(syntheticScan(shift), xyz);
  pcl::io::savePCDFileBinary(path, xyz);
  return path;
}

std::vector<std::string> args(const std::vector<std::string>& more) {
  return concat({"--json", "--sensor-height", "1.7"}, more);
}

using GroundTool = TempDirTest;

TEST_F(GroundTool, RecordLabelsSplitAndGrid) {
  const std::string scan = writeScan(path("scan.pcd"));
  const std::string out = path("out");
  const ToolRun run = runTool(kTool, args({scan, "--labels", out, "--split", out, "--grid", out}));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  ASSERT_EQ(run.outLines().size(), 1u);
  EXPECT_EQ(run.outLines()[0].rfind("{\"schema\":\"ground/1\",", 0), 0u)
      << "schema first: " << run.outLines()[0];
  const json j = run.jsonLines()[0];
  EXPECT_EQ(j["status"], "ok");
  const pcl::PointCloud<pcl::PointXYZL> truth = syntheticScan();
  EXPECT_EQ(j["points"], truth.size());
  EXPECT_GT(j["cells"].get<int>(), 50);
  EXPECT_GT(j["passable_cells"].get<int>(), 30);
  EXPECT_GT(j["time_ms"].get<double>(), 0.0);
  EXPECT_NEAR(j["sensor_height_m"].get<double>(), kHeight, 0.02);

  // Labels: the input's order and organised layout, label 1 on the ground, 0 on the wall.
  pcl::PointCloud<pcl::PointXYZL> labels;
  ASSERT_EQ(pcl::io::loadPCDFile(out + "/scan.labels.pcd", labels), 0);
  ASSERT_EQ(labels.width, truth.width);
  ASSERT_EQ(labels.height, truth.height);
  std::size_t ground = 0, correct = 0, scored = 0;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    if (!std::isfinite(truth[i].x)) {
      EXPECT_EQ(labels[i].label, 0u);
      continue;
    }
    ASSERT_FLOAT_EQ(labels[i].x, truth[i].x) << i;  // the same point at the same index
    ground += labels[i].label;
    ++scored;
    correct += labels[i].label == truth[i].label;
  }
  EXPECT_EQ(ground, j["ground_points"].get<std::size_t>());
  EXPECT_GE(correct, 0.99 * scored);

  // Split: every finite point once, the ground file holding the labelled ground.
  pcl::PointCloud<pcl::PointXYZ> g, rest;
  ASSERT_EQ(pcl::io::loadPCDFile(out + "/scan.ground.pcd", g), 0);
  ASSERT_EQ(pcl::io::loadPCDFile(out + "/scan.nonground.pcd", rest), 0);
  EXPECT_EQ(g.size(), ground);
  EXPECT_EQ(g.size() + rest.size(), scored);

  // Grid: cell centres with the documented fields, the same cells in the CSV.
  pcl::PCLPointCloud2 cells;
  ASSERT_EQ(pcl::io::loadPCDFile(out + "/scan.grid.pcd", cells), 0);
  for (const char* field :
       {"x", "y", "z", "class", "passable", "step", "incline", "roughness", "points"})
    EXPECT_GE(pcl::getFieldIndex(cells, field), 0) << field;
  EXPECT_EQ(cells.width, j["cells"].get<std::uint32_t>());
  std::ifstream csv(out + "/scan.grid.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(
      header.rfind("ring,sector,x_m,y_m,z_m,class,passable,step_m,incline_deg,roughness_m", 0), 0u)
      << header;
  std::size_t rows = 0;
  for (std::string line; std::getline(csv, line);) rows += !line.empty();
  EXPECT_EQ(rows, cells.width);
  // The picture, when this build draws one, is listed with the other outputs.
  const std::vector<std::string> outputs = j["outputs"];
  EXPECT_GE(outputs.size(), 5u);
  if (outputs.size() == 6u) {
    EXPECT_EQ(outputs.back(), out + "/scan.grid.png");
    EXPECT_GT(fs::file_size(out + "/scan.grid.png"), 1000u);
  }
}

TEST_F(GroundTool, ThreadsGiveIdenticalOutput) {
  std::vector<std::string> inputs;
  for (int k = 0; k < 4; ++k) {
    // Different scans: each shifted a little, so that the files' results differ.
    inputs.push_back(writeScan(path("scan" + std::to_string(k) + ".pcd"),
                               Eigen::Vector3d(0.3 * k, -0.2 * k, 0.0)));
  }
  auto runWith = [&](const std::string& threads) {
    std::vector<std::string> a = args({"--threads", threads, "--labels", path("labels" + threads)});
    a.insert(a.end(), inputs.begin(), inputs.end());
    ToolRun run = runTool(kTool, a);
    // time_ms and wall_ms are the fields that may differ.
    return std::regex_replace(run.out, std::regex("\"(time|wall)_ms\":[0-9.e+-]+"), "\"$1_ms\":0") +
           std::to_string(run.exit_code);
  };
  const std::string one = runWith("1"), two = runWith("2");
  EXPECT_EQ(std::regex_replace(one, std::regex("labels1"), "labelsN"),
            std::regex_replace(two, std::regex("labels2"), "labelsN"));
  for (int k = 0; k < 4; ++k) {
    const std::string sa = readBytes(path("labels1/scan" + std::to_string(k) + ".labels.pcd")),
                      sb = readBytes(path("labels2/scan" + std::to_string(k) + ".labels.pcd"));
    EXPECT_FALSE(sa.empty());
    EXPECT_EQ(sa, sb) << "labels of scan " << k;
  }
  // --shard 1/2 takes inputs 1 and 3.
  std::vector<std::string> a = args({"--shard", "1/2"});
  a.insert(a.end(), inputs.begin(), inputs.end());
  const auto lines = runTool(kTool, a).jsonLines();
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0]["file"], inputs[1]);
  EXPECT_EQ(lines[1]["file"], inputs[3]);
  // A sequence (priors carried over) runs too, in order.
  std::vector<std::string> seq = args({"--sequence", "--threads", "2"});
  seq.insert(seq.end(), inputs.begin(), inputs.end());
  const ToolRun run = runTool(kTool, seq);
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(run.jsonLines().size(), 4u);
}

TEST_F(GroundTool, GeoreferencedCloudIsRecentredNotRefused) {
  // UTM-like coordinates, exactly representable in float32 (multiples of 0.5 m).
  const Eigen::Vector3d utm(512345.0, 5401234.0, 250.0);
  const std::string scan = writeScan(path("utm.pcd"), utm);
  const ToolRun run = runTool(kTool, args({scan, "--labels", path("out")}));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const json j = run.jsonLines().at(0);
  ASSERT_EQ(j["status"], "ok") << j.dump();
  ASSERT_TRUE(j.contains("origin_offset"));
  EXPECT_GT(j["ground_points"].get<int>(), 5000);
  pcl::PointCloud<pcl::PointXYZ> input;
  pcl::PCLPointCloud2 labels;
  ASSERT_EQ(pcl::io::loadPCDFile(scan, input), 0);
  ASSERT_EQ(pcl::io::loadPCDFile(path("out/utm.labels.pcd"), labels), 0);
  // Re-centred input: x y z come back as float64 (float32 UTM values held exactly).
  const int fx = pcl::getFieldIndex(labels, "x"), fy = pcl::getFieldIndex(labels, "y");
  ASSERT_GE(fx, 0);
  ASSERT_EQ(labels.fields[fx].datatype, pcl::PCLPointField::FLOAT64);
  for (std::size_t i = 0; i < input.size(); i += 101) {
    if (!std::isfinite(input[i].x)) continue;
    double x, y;
    std::memcpy(&x, &labels.data[i * labels.point_step + labels.fields[fx].offset], 8);
    std::memcpy(&y, &labels.data[i * labels.point_step + labels.fields[fy].offset], 8);
    EXPECT_EQ(x, input[i].x) << "the file's own coordinates, point " << i;
    EXPECT_EQ(y, input[i].y) << i;
  }
}

TEST_F(GroundTool, NoReturnsAtTheOriginAreNeverGround) {
  pcl::PointCloud<pcl::PointXYZ> xyz;
  pcl::copyPointCloud(syntheticScan(), xyz);
  for (std::size_t i = 0; i < xyz.size(); i += 7) xyz[i] = pcl::PointXYZ(0.f, 0.f, 0.f);
  pcl::io::savePCDFileBinary(path("zeros.pcd"), xyz);
  const ToolRun run =
      runTool(kTool, args({path("zeros.pcd"), "--min-range", "0", "--labels", path("out")}));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  pcl::PointCloud<pcl::PointXYZL> labels;
  ASSERT_EQ(pcl::io::loadPCDFile(path("out/zeros.labels.pcd"), labels), 0);
  for (std::size_t i = 0; i < xyz.size(); i += 7) ASSERT_EQ(labels[i].label, 0u) << i;
  EXPECT_NEAR(run.jsonLines().at(0)["sensor_height_m"].get<double>(), kHeight, 0.02)
      << "the zeros pulled no plane";
}

TEST_F(GroundTool, CameraFrameFloorIsGround) {
  // The same scan seen in a camera's optical frame (x right, y down, z forward).
  pcl::PointCloud<pcl::PointXYZ> xyz;
  for (const auto& p : syntheticScan())
    if (std::isfinite(p.x) && p.x > 0.5f) xyz.push_back(pcl::PointXYZ(-p.y, -p.z, p.x));
  pcl::io::savePCDFileBinary(path("camera.pcd"), xyz);
  const json j = runTool(kTool, args({path("camera.pcd"), "--camera-frame"})).jsonLines().at(0);
  ASSERT_EQ(j["status"], "ok") << j.dump();
  EXPECT_NEAR(j["sensor_height_m"].get<double>(), kHeight, 0.02);
  EXPECT_GT(j["ground_points"].get<double>(), 0.9 * static_cast<double>(xyz.size()) - 2000.0);
}

TEST_F(GroundTool, EveryBadInputIsNamedAndTheBatchGoesOn) {
  const std::string good = writeScan(path("good.pcd"));
  std::string junk;
  for (int i = 0; i < 4096; ++i) junk += static_cast<char>((i * 7919) & 0xff);
  writeBytes(path("junk.pcd"), junk);
  writeBytes(path("empty.pcd"), "");
  writeBytes(
      path("abc.pcd"),
      "# .PCD v0.7\nVERSION 0.7\nFIELDS a b c\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 2\n"
      "HEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\nDATA ascii\n1 2 3\n4 5 6\n");
  writeBytes(
      path("none.pcd"),
      "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 0\n"
      "HEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 0\nDATA ascii\n");
  pcl::PointCloud<pcl::PointXYZ> nan(10, 10, pcl::PointXYZ(NAN, NAN, NAN));
  nan.is_dense = false;
  pcl::io::savePCDFileBinary(path("nan.pcd"), nan);
  pcl::PointCloud<pcl::PointXYZ> far;
  for (int i = 0; i < 200; ++i) far.push_back(pcl::PointXYZ(1.f, 0.01f * i, -0.5f));
  far.push_back(pcl::PointXYZ(3e7f, 0.f, 0.f));
  pcl::io::savePCDFileBinary(path("far.pcd"), far);
  pcl::PointCloud<pcl::PointXYZ> inf = far;
  inf.back() = pcl::PointXYZ(INFINITY, 0.f, 0.f);
  pcl::io::savePCDFileBinary(path("inf.pcd"), inf);
  writeBytes(path("cloud.xyz"), "1 2 3\n");
  writeTruncatedCopy(good, path("cut.pcd"), 0.5);
  const std::vector<std::pair<std::string, std::string>> bad = {
      {path("missing.pcd"), "no such file"}, {path("junk.pcd"), "PCD"},
      {path("empty.pcd"), "empty"},          {path("abc.pcd"), "no x/y/z"},
      {path("none.pcd"), "empty cloud"},     {path("far.pcd"), "absurd"},
      {path("inf.pcd"), "infinite"},         {path("cut.pcd"), "truncated"},
      {path("cloud.xyz"), "unsupported"}};
  std::vector<std::string> a = args({});
  for (const auto& [file, reason] : bad) a.push_back(file);
  a.push_back(good);
  const ToolRun run = runTool(kTool, a);
  EXPECT_EQ(run.exit_code, 1) << run.err;
  const auto lines = run.jsonLines();
  ASSERT_EQ(lines.size(), bad.size() + 1);
  for (std::size_t k = 0; k < bad.size(); ++k) {
    EXPECT_EQ(lines[k]["file"], bad[k].first);
    EXPECT_EQ(lines[k]["status"], "error") << bad[k].first;
    EXPECT_NE(lines[k]["error"].get<std::string>().find(bad[k].second), std::string::npos)
        << lines[k].dump();
  }
  EXPECT_EQ(lines.back()["status"], "ok");
  // Without --json the failures go to stderr, one line each naming the file.
  std::vector<std::string> plain = {"--sensor-height", "1.7", path("missing.pcd"), good};
  const ToolRun text = runTool(kTool, plain);
  EXPECT_EQ(text.exit_code, 1);
  EXPECT_NE(text.err.find("pcl_terrain_ground: " + path("missing.pcd") + ": "), std::string::npos)
      << text.err;
  EXPECT_NE(text.out.find(good + ": "), std::string::npos) << text.out;
}

TEST_F(GroundTool, UsageErrorsExitTwo) {
  const std::string scan = writeScan(path("scan.pcd"));
  for (const std::vector<std::string>& bad :
       {std::vector<std::string>{"--attitude", "sideways", scan},
        {"--min-range", "-1", scan},
        {"--min-range", "50", "--max-range", "10", scan},
        {"--cell-size", "0", scan},
        {"--preset", "mars", scan},
        {"--sensor-pitch", "95", scan},
        {"--threads", "0", scan},
        {"--shard", "3/2", scan},
        {"--bogus", scan},
        {}}) {
    const ToolRun run = runTool(kTool, bad);
    EXPECT_EQ(run.exit_code, 2) << ::testing::PrintToString(bad) << "\n" << run.err;
    EXPECT_FALSE(run.err.empty());
  }
  const ToolRun help = runTool(kTool, {"--help"});
  EXPECT_EQ(help.exit_code, 0);
  for (const char* option :
       {"--sensor-height", "--sensor-pitch", "--sensor-roll", "--min-range", "--max-range",
        "--cell-size", "--labels", "--split", "--grid", "--json", "--threads", "--shard"})
    EXPECT_NE(help.out.find(option), std::string::npos) << option;
}

// --map: two scans of the wall scene 2 m apart with KITTI poses; the map_server pair and the
// cells are written, the wall is occupied, the ground in front of it free.
TEST_F(GroundTool, MapFromADriveWithPoses) {
  const std::string a = writeScan(path("000000.pcd")), b = writeScan(path("000001.pcd"));
  std::ofstream(path("poses.txt")) << "1 0 0 0 0 1 0 0 0 0 1 0\n"
                                   << "1 0 0 0 0 1 0 0 0 0 1 0\n";
  const std::string out = path("map");
  const ToolRun run =
      runTool(kTool, {"--sensor-height", "1.7", a, b, "--map", out, "--poses", path("poses.txt"),
                      "--map-resolution", "0.5", "--map-extent", "-20,-10,30,10"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("map: 100 x 40 cells of 0.5 m"), std::string::npos) << run.out;
  for (const char* f : {"map.pgm", "map.yaml", "map_cells.pcd"})
    EXPECT_TRUE(fs::exists(out + "/" + f)) << f;
  // With --json: one record per scan, then the map's, listing every file written.
  const ToolRun js =
      runTool(kTool, {"--sensor-height", "1.7", a, b, "--map", out, "--poses", path("poses.txt"),
                      "--map-resolution", "0.5", "--map-extent", "-20,-10,30,10", "--json"});
  ASSERT_EQ(js.exit_code, 0) << js.err;
  const std::vector<json> records = js.jsonLines();
  ASSERT_EQ(records.size(), 3u) << js.out;
  EXPECT_EQ(records[0]["file"], a);
  EXPECT_EQ(records[1]["file"], b);
  const json& m = records[2];
  EXPECT_EQ(m["schema"], "ground/1");
  EXPECT_EQ(m["file"], out);
  EXPECT_EQ(m["status"], "ok");
  EXPECT_EQ(m["map"]["cols"], 100);
  EXPECT_EQ(m["map"]["rows"], 40);
  EXPECT_EQ(m["map"]["resolution_m"], 0.5);
  EXPECT_EQ(m["map"]["scans"], 2);
  EXPECT_GT(m["map"]["known_cells"].get<int>(), 100);
  const std::vector<std::string> outputs = m["outputs"];
  for (const char* f : {"map.pgm", "map.yaml", "map_cells.pcd"})
    EXPECT_NE(std::find(outputs.begin(), outputs.end(), out + "/" + f), outputs.end()) << f;
  for (const std::string& f : outputs) EXPECT_TRUE(fs::exists(f)) << f;
  std::ifstream yaml(out + "/map.yaml");
  const std::string text((std::istreambuf_iterator<char>(yaml)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("resolution: 0.5\n"), std::string::npos) << text;
  EXPECT_NE(text.find("origin: [-20, -10, 0.0]\n"), std::string::npos) << text;
  // The wall at x = 12 m (sensor frame; the pose is the identity, so the map frame too): occupied
  // pixels in its column, free ones at x = 6 m. Row 0 of the PGM is y = +10 m.
  std::ifstream pgm(out + "/map.pgm", std::ios::binary);
  std::string magic, comment;
  int w = 0, h = 0, maxval = 0;
  pgm >> magic >> std::ws;
  std::getline(pgm, comment);
  pgm >> w >> h >> maxval;
  pgm.get();
  ASSERT_EQ(w, 100);
  ASSERT_EQ(h, 40);
  std::string px(static_cast<std::size_t>(w) * h, '\0');
  pgm.read(px.data(), static_cast<std::streamsize>(px.size()));
  auto pixel = [&](double x, double y) {
    const int c = static_cast<int>((x + 20.0) / 0.5),
              r = h - 1 - static_cast<int>((y + 10.0) / 0.5);
    return static_cast<unsigned char>(px[r * w + c]);
  };
  EXPECT_EQ(pixel(12.1, 0.2), 0) << "the wall";
  EXPECT_EQ(pixel(6.2, 0.2), 254) << "the ground before it";
}

// --map with each scan's own outputs: --labels, --split and --grid are written per scan as with
// --sequence (the same segmentation carrying priors, so the same bytes), --threads is a note.
TEST_F(GroundTool, MapAlsoWritesEachScansOutputs) {
  const std::string a = writeScan(path("000000.pcd")), b = writeScan(path("000001.pcd"));
  const std::vector<std::string> common = {"--sensor-height", "1.7", a, b, "--json"};
  auto outputsOf = [&](const std::string& tag, std::vector<std::string> more) {
    for (const char* kind : {"labels", "split", "grid"}) {
      more.push_back(std::string("--") + kind);
      more.push_back(path(tag + "_" + kind));
    }
    return runTool(kTool, concat(common, more));
  };
  const ToolRun mapped = outputsOf("mapped", {"--map", path("map"), "--map-resolution", "0.5",
                                              "--map-extent", "-20,-10,30,10", "--threads", "2"});
  ASSERT_EQ(mapped.exit_code, 0) << mapped.err;
  EXPECT_NE(mapped.err.find("--map: processing the inputs one after another"), std::string::npos)
      << mapped.err;
  const ToolRun sequence = outputsOf("sequence", {"--sequence"});
  ASSERT_EQ(sequence.exit_code, 0) << sequence.err;
  const std::vector<json> records = mapped.jsonLines();
  ASSERT_EQ(records.size(), 3u) << mapped.out;
  for (int k = 0; k < 2; ++k) {
    const std::string stem = k ? "000001" : "000000";
    const std::vector<std::string> written = records[k]["outputs"];
#ifdef PCL_TERRAIN_GROUND_PNG
    const std::size_t pictures = 1;  // the grid's PNG
#else
    const std::size_t pictures = 0;
#endif
    // labels, ground, nonground, grid PCD and CSV
    EXPECT_EQ(written.size(), 5u + pictures) << records[k];
    for (const std::string& f : written) EXPECT_TRUE(fs::exists(f)) << f;
    for (const std::string& f : {"labels/" + stem + ".labels.pcd", "split/" + stem + ".ground.pcd",
                                 "grid/" + stem + ".grid.csv"}) {
      const std::string kind = f.substr(0, f.find('/')), name = f.substr(f.find('/') + 1);
      EXPECT_EQ(readBytes(path("mapped_" + kind) + "/" + name),
                readBytes(path("sequence_" + kind) + "/" + name))
          << f;
    }
  }
}

TEST_F(GroundTool, MapRefusesBadPoseFilesNamingTheLine) {
  const std::string a = writeScan(path("000000.pcd")), b = writeScan(path("000001.pcd"));
  struct Bad {
    const char* text;
    const char* where;
  };
  for (const Bad& bad :
       {Bad{"1 0 0 0 0 1 0 0 0 0 1 0\n1 0 0 0 0 1 0 0 0 0 1\n", ":2: 11 columns"},
        Bad{"1 0 0 0 0 1 0 0 0 0 1 0\n", ":2: the file ends after 1 poses"},
        Bad{"1 0 0 0 0 1 0 0 0 0 1 0\n1 0 0 nan 0 1 0 0 0 0 1 0\n", ":2: 'nan'"},
        Bad{"1 0 0 0 0 1 0 0 0 0 1 0\n0 0 0 0 0 0 0 0 0 0 0 0\n", ":2: not a rotation"}}) {
    std::ofstream(path("bad.txt")) << bad.text;
    const ToolRun run = runTool(kTool, {a, b, "--map", path("map"), "--poses", path("bad.txt")});
    EXPECT_EQ(run.exit_code, 1) << bad.where << "\n" << run.err;
    EXPECT_NE(run.err.find(path("bad.txt") + bad.where), std::string::npos) << run.err;
    EXPECT_FALSE(fs::exists(path("map") + "/map.yaml")) << "nothing written for a bad pose file";
  }
  const ToolRun help = runTool(kTool, {"--help"});
  for (const char* option : {"--map", "--poses", "--pose-format", "--calibration",
                             "--map-resolution", "--map-size", "--map-extent"})
    EXPECT_NE(help.out.find(option), std::string::npos) << option;
}

#ifdef PCL_TERRAIN_GROUND_PNG
// The grid's picture is drawn by a plugin loaded on demand (issue 28): a binary whose plugin is
// missing still segments and writes its clouds; only the picture fails, with a reason naming it.
TEST_F(GroundTool, MissingPicturePluginFailsThePictureWithAReason) {
  const std::string scan = writeScan(path("scan.pcd"));
  const std::string lone = path("bin/pcl_terrain_ground");
  fs::create_directories(path("bin"));
  fs::copy_file(kTool, lone);
  fs::permissions(lone, fs::perms::owner_all);
  const ToolRun plain = runTool(lone, args({scan}));
  ASSERT_EQ(plain.exit_code, 0) << plain.err;  // no picture asked: the plugin is never looked for
  const ToolRun run = runTool(lone, args({scan, "--grid", path("out")}));
  EXPECT_EQ(run.exit_code, 1) << run.err;
  const json j = run.jsonLines().at(0);
  EXPECT_EQ(j["status"], "error");
  EXPECT_NE(j["error"].get<std::string>().find(
                "the plugin libpcl_terrain_ground_pictures.so is not installed (looked for " +
                path("bin/libpcl_terrain_ground_pictures.so")),
            std::string::npos)
      << j.dump();
  EXPECT_TRUE(fs::exists(path("out/scan.grid.pcd")));
}
#endif

}  // namespace ground_tool_test
