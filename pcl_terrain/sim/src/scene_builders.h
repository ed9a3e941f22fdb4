#pragma once
// Internal: the scene builders, grouped by domain in scenes_indoor.cpp, scenes_outdoor.cpp,
// scenes_planetary.cpp.
#include <pcl_terrain/sim/scene_library.h>

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace pcl_terrain::sim::detail {

/// Parsed parameter values of one scene.
struct Params {
  std::map<std::string, double> numbers;
  std::map<std::string, std::vector<double>> lists;
  double operator()(const std::string& key) const { return numbers.at(key); }
  float f(const std::string& key) const { return static_cast<float>(numbers.at(key)); }
};

using Builder = std::function<Scene(const Params&, std::uint64_t)>;

struct BuilderEntry {
  SceneKind kind;
  Builder build;
};

std::vector<double> parseList(const std::string& scene, const std::string& key,
                              const std::string& text);

std::vector<BuilderEntry> indoorBuilders();
std::vector<BuilderEntry> outdoorBuilders();
std::vector<BuilderEntry> planetaryBuilders();

inline std::vector<BuilderEntry> allBuildersList() {
  std::vector<BuilderEntry> all;
  for (auto part : {indoorBuilders(), outdoorBuilders(), planetaryBuilders()})
    all.insert(all.end(), part.begin(), part.end());
  return all;
}

constexpr float kDeg = 3.14159265358979f / 180.f;

/// Sets a uniform pose range around the origin (robot facing +x).
inline void poseBox(Scene& s, float x0, float x1, float y0, float y1, float yaw_deg) {
  s.pose_range = {x0, x1, y0, y1, -yaw_deg * kDeg, yaw_deg * kDeg, 0.f};
}

}  // namespace pcl_terrain::sim::detail
