// The scene label from visible geometry: what the sensor saw, not what the scene was called.
#include <pcl_terrain/sim/scene_label.h>

#include <algorithm>
#include <cmath>

namespace pcl_terrain::sim {
namespace {

double inclineOf(const VisibleFace& f) {
  return std::acos(std::min(1.0, std::abs(f.nz)));
}

}  // namespace

SceneLabel computeSceneLabel(std::vector<VisibleFace> faces, double sensor_height,
                             const RobotLimits& limits, const SceneLabelRules& rules) {
  SceneLabel label;
  std::size_t total = 0, obstacle = 0;
  std::vector<VisibleFace> terrain;
  for (const auto& f : faces) {
    // The riser of a curb or a post is part of that terrain, not an obstacle, and no plane a
    // plane detector would drive on: it counts nowhere.
    if (f.neutral) continue;
    total += f.count;
    if (f.obstacle || inclineOf(f) > rules.max_terrain_incline)
      obstacle += f.count;
    else
      terrain.push_back(f);
  }
  label.points = total;
  if (total < rules.min_points || total == 0) return label;
  label.valid = true;
  // Coplanar faces (a platform continuing into a ground plane, stepfield posts of one height)
  // are one surface for a plane detector, so they count together.
  std::sort(terrain.begin(), terrain.end(),
            [](const auto& a, const auto& b) { return a.count > b.count; });
  std::vector<VisibleFace> groups;
  const double cos_tol = std::cos(rules.coplanar_angle);
  for (const auto& f : terrain) {
    bool merged = false;
    for (auto& g : groups) {
      const double c = f.nx * g.nx + f.ny * g.ny + f.nz * g.nz;
      if (c >= cos_tol && std::abs(f.d - g.d) <= rules.coplanar_offset) {
        g.count += f.count;
        merged = true;
        break;
      }
    }
    if (!merged) groups.push_back(f);
  }
  label.obstacle_share = static_cast<double>(obstacle) / static_cast<double>(total);
  if (groups.empty()) return label;  // all obstacle
  const auto dom = *std::max_element(
      groups.begin(), groups.end(), [](const auto& a, const auto& b) { return a.count < b.count; });
  label.dominant_share = static_cast<double>(dom.count) / static_cast<double>(total);
  label.incline = inclineOf(dom);
  label.step =
      (std::abs(dom.nz) > 1e-6 ? dom.d / dom.nz : 0.0) + sensor_height;  // plane z under the sensor
  if (label.obstacle_share > rules.max_obstacle_share ||
      label.dominant_share < rules.min_dominant_share) {
    label.terrain_class = TerrainClass::Obstacle;
    label.passable = false;
    return label;
  }
  if (label.incline >= rules.ramp_min_incline) {
    label.terrain_class = TerrainClass::Ramp;
    label.passable = label.incline <= limits.max_incline;
  } else if (std::abs(label.step) <= rules.floor_tolerance) {
    label.terrain_class = TerrainClass::Floor;
    label.passable = true;
  } else {
    label.terrain_class = label.step > 0 ? TerrainClass::Plateau : TerrainClass::Canyon;
    label.passable = std::abs(label.step) <= limits.max_step;
  }
  return label;
}

}  // namespace pcl_terrain::sim
