#include "viz_test_scenes.h"

#include <support/synthetic_clouds.h>

#include <filesystem>
#include <stdexcept>
#include <vector>

namespace pcl_terrain::viz::test {

pcl::PointCloud<pcl::PointXYZ> sceneCloud(const std::string& name) {
  namespace syn = pcl_terrain::synthetic;
  syn::SensorSpec sensor;
  sensor.noise_sigma = 0.005;
  const float h = static_cast<float>(kSensorHeight);
  if (name == "floor") return syn::renderHeightField(syn::floorScene(h), sensor, 1);
  if (name == "ramp") return syn::renderHeightField(syn::rampScene(h, 1.0f, 25.0f), sensor, 2);
  if (name == "clutter") return syn::renderHeightField(syn::clutterScene(h, 3), sensor, 3);
  throw std::invalid_argument("unknown scene " + name);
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

ViewOptions sceneOptions(const PlaneHoughSpace& space, const std::string& name, int w, int h) {
  ViewOptions o;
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
