#include "tool_inputs.h"

#include "tool_runner.h"

#include <pcl_terrain/common/angles.h>
#include <pcl_terrain/sim/scene_library.h>
#include <pcl_terrain/sim/simulator.h>

#include <pcl/common/io.h>
#include <pcl/io/pcd_io.h>

#include <filesystem>
#include <random>
#include <vector>

#ifdef PCL_TERRAIN_TEXTON_TOOL
#include <pcl_terrain/texton/image_io.h>
#endif

namespace pcl_terrain::test {

void writeStepfieldFrame(const std::string& path) {
  SensorMount mount;
  mount.height = 0.75;
  mount.pitch = deg2rad(40.0);
  const sim::Snapshot snap =
      sim::Simulator(sim::makeSensor("sr3000"))
          .render(sim::makeScene("stepfield", {{"distance", "0.3"}}, 3), mount, {}, 4);
  pcl::PointCloud<pcl::PointXYZ> cloud;
  pcl::copyPointCloud(snap.sensor_cloud, cloud);
  pcl::io::savePCDFileBinary(path, cloud);
}

int writeTinyTextonModel(const std::string& dir, const std::string& model, unsigned seed) {
#ifdef PCL_TERRAIN_TEXTON_TOOL
  std::mt19937 rng(seed);
  for (int c = 0; c < 2; ++c)
    for (int i = 0; i < 2; ++i) {
      std::vector<std::uint8_t> rgb(64 * 64 * 3);
      std::uniform_int_distribution<int> px(c * 120, c * 120 + 100);
      for (auto& v : rgb) v = static_cast<std::uint8_t>(px(rng));
      const std::string folder = dir + "/" + char('a' + c);
      std::filesystem::create_directories(folder);
      texton::writeRgbPng(folder + "/" + std::to_string(i) + ".png", 64, 64, rgb);
    }
  return runTool(toolPath("pcl_terrain_texton"),
                 {"train", dir, "-o", model, "--samples", "100", "--textons", "8"})
      .exit_code;
#else
  (void)dir, (void)model, (void)seed;
  return -1;
#endif
}

}  // namespace pcl_terrain::test
