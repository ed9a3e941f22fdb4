#include "pcl_terrain/common/terrain_class.h"

namespace pcl_terrain {

const char* toString(TerrainClass c) {
  switch (c) {
    case TerrainClass::Floor:
      return "floor";
    case TerrainClass::Ramp:
      return "ramp";
    case TerrainClass::Plateau:
      return "plateau";
    case TerrainClass::Canyon:
      return "canyon";
    case TerrainClass::Obstacle:
      return "obstacle";
  }
  return "obstacle";
}

std::optional<TerrainClass> terrainClassFromString(const std::string& name) {
  for (TerrainClass c : {TerrainClass::Floor, TerrainClass::Ramp, TerrainClass::Plateau,
                         TerrainClass::Canyon, TerrainClass::Obstacle}) {
    if (name == toString(c)) return c;
  }
  return std::nullopt;
}

}  // namespace pcl_terrain
