#include "viz_test_scenes.h"

#include <pcl_terrain/common/angles.h>
#include <pcl_terrain/sim/scene_library.h>
#include <pcl_terrain/sim/sensor_model.h>

#include <filesystem>
#include <map>
#include <stdexcept>
#include <vector>

namespace pcl_terrain::viz::test {

sim::Snapshot sceneSnapshot(const std::string& name) {
  SensorMount mount;
  mount.height = kSensorHeight;
  mount.pitch = deg2rad(20.0);
  const sim::Simulator simulator(sim::makeSensor("sr3000"));
  auto render = [&](const std::string& scene, const std::map<std::string, std::string>& params,
                    std::uint64_t seed) {
    return simulator.render(sim::makeScene(scene, params, seed), mount, {}, seed);
  };
  if (name == "floor") return render("lab_floor", {{"background", "0"}}, 1);
  if (name == "ramp") return render("ramp", {{"angle", "25"}, {"distance", "1"}}, 2);
  if (name == "clutter") return render("floor_obstacles", {{"count", "12"}, {"size", "0.3"}}, 3);
  if (name == "wall") return render("wall", {{"distance", "3"}}, 7);
  throw std::invalid_argument("unknown scene " + name);
}

pcl::PointCloud<pcl::PointXYZ> sceneCloud(const std::string& name) {
  const sim::Snapshot snap = sceneSnapshot(name);
  pcl::PointCloud<pcl::PointXYZ> cloud(snap.robot_cloud.width, snap.robot_cloud.height);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const auto& p = snap.robot_cloud[i];
    cloud[i] = pcl::PointXYZ(p.x, p.y, p.z - static_cast<float>(kSensorHeight));
  }
  cloud.is_dense = false;
  return cloud;
}

PlaneHoughSpace sceneSpace(const std::string& name) {
  const pcl::PointCloud<pcl::PointXYZ> cloud = sceneCloud(name);
  std::vector<float> x, y, z;
  for (const auto& p : cloud) {
    x.push_back(p.x);
    y.push_back(p.y);
    z.push_back(p.z);
  }
  PlaneHoughSpace space;
  space.vote(x.data(), y.data(), z.data(), x.size());
  return space;
}

ViewSettings sceneOptions(const PlaneHoughSpace& space, const std::string& name, int w, int h) {
  ViewSettings o;
  o.width = w;
  o.height = h;
  o.title = "synthetic " + name;
  o.floor_bin = floorBinOf(space, kSensorHeight);
  return o;
}

std::string outputDir() {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "pcl_terrain_test_viz";
  std::filesystem::create_directories(dir);
  return dir.string();
}

}  // namespace pcl_terrain::viz::test
