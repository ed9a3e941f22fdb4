#include <pcl_terrain/sim/label.h>

#include <pcl_terrain/common/enum_names.h>

namespace pcl_terrain::sim {
namespace {
constexpr EnumName<SurfaceKind> kNames[] = {{SurfaceKind::None, "none"},
                                            {SurfaceKind::Ground, "ground"},
                                            {SurfaceKind::Ramp, "ramp"},
                                            {SurfaceKind::Platform, "platform"},
                                            {SurfaceKind::Wall, "wall"},
                                            {SurfaceKind::Box, "box"},
                                            {SurfaceKind::Vegetation, "vegetation"},
                                            {SurfaceKind::Trunk, "trunk"},
                                            {SurfaceKind::Rock, "rock"},
                                            {SurfaceKind::Post, "post"},
                                            {SurfaceKind::Cloth, "cloth"},
                                            {SurfaceKind::Vehicle, "vehicle"},
                                            {SurfaceKind::Railing, "railing"},
                                            {SurfaceKind::Rubble, "rubble"},
                                            {SurfaceKind::Regolith, "regolith"},
                                            {SurfaceKind::CraterRim, "crater_rim"}};
}  // namespace

const char* toString(SurfaceKind kind) {
  return enumName(kNames, kind, "unknown");
}

}  // namespace pcl_terrain::sim
