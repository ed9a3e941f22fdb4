#include "pcl_terrain/common/terrain_class.h"

#include "pcl_terrain/common/enum_names.h"

namespace pcl_terrain {
namespace {
constexpr EnumName<TerrainClass> kNames[] = {{TerrainClass::Floor, "floor"},
                                             {TerrainClass::Ramp, "ramp"},
                                             {TerrainClass::Plateau, "plateau"},
                                             {TerrainClass::Canyon, "canyon"},
                                             {TerrainClass::Obstacle, "obstacle"}};
}  // namespace

const char* toString(TerrainClass c) {
  return enumName(kNames, c, "obstacle");
}

std::optional<TerrainClass> terrainClassFromString(const std::string& name) {
  return enumFromName(kNames, name);
}

}  // namespace pcl_terrain
