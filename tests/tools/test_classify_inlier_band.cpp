// pcl_terrain_classify --inlier-distance reaches the labels (issue 12: it was read and checked but
// never copied into the job, so every band gave the 0.1 m labels): two bands give nested label
// sets, and every point labelled with the narrow band lies within it of the reported plane.
#include "tool_runner.h"

#include <pcl_terrain/common/sensor_mount.h>

#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

using namespace pcl_terrain::test;
namespace fs = std::filesystem;

TEST(ClassifyInlierBand, LabelsFollowTheBand) {
  const char* src = std::getenv("PCL_TERRAIN_SOURCE_DIR");
  const std::string sample = std::string(src ? src : ".") + "/samples/classify/floor.pcd";
  const std::string out = makeTempDir("inlier_band");
  // The sample's sensor: 0.5 m up, pitched 20 deg down.
  auto run = [&](const std::string& band) {
    const std::string dir = out + "/" + band;
    const ToolRun r = runTool(PCL_TERRAIN_CLASSIFY_TOOL,
                              {"--json", "--sensor-height", "0.5", "--sensor-pitch", "20",
                               "--inlier-distance", band, "--labels", dir, sample});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    pcl::PointCloud<pcl::PointXYZL> labels;
    EXPECT_EQ(pcl::io::loadPCDFile(dir + "/floor.labels.pcd", labels), 0);
    return std::make_pair(nlohmann::json::parse(r.outLines().at(0)), labels);
  };
  const auto [narrow_record, narrow] = run("0.002");
  const auto [wide_record, wide] = run("0.1");
  ASSERT_EQ(narrow.size(), wide.size());
  std::size_t n = 0, w = 0;
  for (std::size_t i = 0; i < narrow.size(); ++i) {
    n += narrow[i].label;
    w += wide[i].label;
    if (narrow[i].label) {
      EXPECT_EQ(wide[i].label, 1u) << "the narrow band's points are in the wide one, " << i;
    }
  }
  EXPECT_EQ(n, narrow_record["drivable_points"].get<std::size_t>());
  EXPECT_EQ(w, wide_record["drivable_points"].get<std::size_t>());
  EXPECT_GT(w, 20000u);
  EXPECT_LT(n, w) << "2 mm keeps fewer of the floor's points than 0.1 m";
  EXPECT_GT(n, 0u);
  // Each narrow-band point lies within 2 mm of the plane (robot frame: the mount levels and lifts
  // it).
  pcl_terrain::SensorMount mount;
  mount.height = 0.5;
  mount.pitch = 20.0 * M_PI / 180.0;
  const auto c = narrow_record["plane"]["coefficients"];
  const Eigen::Vector3d normal(c[0].get<double>(), c[1].get<double>(), c[2].get<double>());
  for (std::size_t i = 0; i < narrow.size(); ++i) {
    if (!narrow[i].label) continue;
    const Eigen::Vector3d p =
        mount.robotFromSensor() * Eigen::Vector3d(narrow[i].x, narrow[i].y, narrow[i].z);
    ASSERT_LE(std::abs(normal.dot(p) + c[3].get<double>()), 0.002 + 1e-4) << "point " << i;
  }
  fs::remove_all(out);
}
