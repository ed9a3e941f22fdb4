// The manifest line (sim/manifest_record.h): what pcl_terrain_simulate writes is what
// pcl_terrain_eval reads back, field for field, and a bad line is refused naming its key.
#include <pcl_terrain/common/angles.h>
#include <pcl_terrain/sim/manifest_record.h>

#include <gtest/gtest.h>

#include <string>

namespace pcl_terrain::sim {
namespace {

ManifestEntry rampSnapshot() {
  ManifestEntry e;
  e.file = "tof/tof_00007_ramp.pcd";
  e.dataset = "tof";
  e.scene = "ramp";
  e.tag = "ramp 20";
  e.sensor = "usarsim_tof";
  e.terrain_class = TerrainClass::Ramp;
  e.passable = true;
  e.robot_frame = false;
  e.mount.height = 0.75;
  e.mount.forward = 0.1;
  e.mount.pitch = deg2rad(30.0);
  e.mount.roll = deg2rad(-2.0);
  e.mount.yaw = deg2rad(5.0);
  e.points = 25344;
  e.seed = 18446744073709551615ull;  // the largest seed survives as written
  e.sunlight = 0.25;
  return e;
}

std::string messageOf(const nlohmann::json& line) {
  try {
    manifestEntryFromJson(line);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(ManifestRecord, ALineReadsBackAsWritten) {
  const ManifestEntry e = rampSnapshot();
  const nlohmann::json line = toManifestLine(e);
  EXPECT_EQ(line["class"], "ramp");
  EXPECT_EQ(line["frame"], "sensor");
  EXPECT_DOUBLE_EQ(line["pitch_deg"].get<double>(), 30.0);
  const ManifestEntry back = manifestEntryFromJson(nlohmann::json::parse(line.dump()));
  EXPECT_EQ(back.file, e.file);
  EXPECT_EQ(back.dataset, e.dataset);
  EXPECT_EQ(back.scene, e.scene);
  EXPECT_EQ(back.tag, e.tag);
  EXPECT_EQ(back.sensor, e.sensor);
  EXPECT_TRUE(back.valid);
  EXPECT_EQ(back.terrain_class, TerrainClass::Ramp);
  EXPECT_TRUE(back.passable);
  EXPECT_FALSE(back.robot_frame);
  EXPECT_DOUBLE_EQ(back.mount.height, 0.75);
  EXPECT_DOUBLE_EQ(back.mount.forward, 0.1);
  EXPECT_NEAR(back.mount.pitch, e.mount.pitch, 1e-15);
  EXPECT_NEAR(back.mount.roll, e.mount.roll, 1e-15);
  EXPECT_NEAR(back.mount.yaw, e.mount.yaw, 1e-15);
  EXPECT_EQ(back.points, 25344u);
  EXPECT_EQ(back.seed, e.seed);
  EXPECT_DOUBLE_EQ(back.sunlight, 0.25);
}

TEST(ManifestRecord, AnUnlabelledSnapshotSaysNoneAndIsNotPassable) {
  ManifestEntry e = rampSnapshot();
  e.valid = false;
  const nlohmann::json line = toManifestLine(e);
  EXPECT_EQ(line["class"], "none");
  EXPECT_EQ(line["passable"], false);
  EXPECT_FALSE(manifestEntryFromJson(line).valid);
}

TEST(ManifestRecord, DefaultsOfAHandWrittenLine) {
  const ManifestEntry e =
      manifestEntryFromJson({{"file", "a.pcd"}, {"class", "floor"}, {"passable", true}});
  EXPECT_EQ(e.tag, "");  // the scene's, which is empty here
  EXPECT_TRUE(e.valid);
  EXPECT_TRUE(e.robot_frame);
  EXPECT_DOUBLE_EQ(e.mount.height, SensorMount().height);
  EXPECT_EQ(manifestEntryFromJson(
                {{"file", "a.pcd"}, {"class", "floor"}, {"passable", true}, {"scene", "s"}})
                .tag,
            "s");
}

TEST(ManifestRecord, ABadLineIsRefusedNamingItsKey) {
  nlohmann::json line = toManifestLine(rampSnapshot());
  line.erase("file");
  EXPECT_EQ(messageOf(line), "'file' is missing");
  line = toManifestLine(rampSnapshot());
  line["pitch_deg"] = "20";
  EXPECT_EQ(messageOf(line), "'pitch_deg' must be a number (is \"20\")");
  line = toManifestLine(rampSnapshot());
  line["frame"] = "world";
  EXPECT_EQ(messageOf(line), "'frame' is 'world', must be \"robot\" or \"sensor\"");
  line = toManifestLine(rampSnapshot());
  line["class"] = "lava";
  EXPECT_EQ(messageOf(line), "unknown class 'lava'");
  line = toManifestLine(rampSnapshot());
  line["points"] = -1;
  EXPECT_NE(messageOf(line).find("'points' must be a whole number"), std::string::npos);
  line = toManifestLine(rampSnapshot());
  line["sensor_height_m"] = 1e308;
  EXPECT_NE(messageOf(line).find("sensor mount"), std::string::npos) << messageOf(line);
  EXPECT_EQ(messageOf(nlohmann::json::array()), "expected a JSON object");
}

}  // namespace
}  // namespace pcl_terrain::sim
