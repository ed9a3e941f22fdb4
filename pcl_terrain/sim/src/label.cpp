#include <pcl_terrain/sim/label.h>

namespace pcl_terrain::sim {

const char* toString(SurfaceKind kind) {
  switch (kind) {
    case SurfaceKind::None:
      return "none";
    case SurfaceKind::Ground:
      return "ground";
    case SurfaceKind::Ramp:
      return "ramp";
    case SurfaceKind::Platform:
      return "platform";
    case SurfaceKind::Wall:
      return "wall";
    case SurfaceKind::Box:
      return "box";
    case SurfaceKind::Vegetation:
      return "vegetation";
    case SurfaceKind::Trunk:
      return "trunk";
    case SurfaceKind::Rock:
      return "rock";
    case SurfaceKind::Post:
      return "post";
    case SurfaceKind::Cloth:
      return "cloth";
    case SurfaceKind::Vehicle:
      return "vehicle";
    case SurfaceKind::Railing:
      return "railing";
    case SurfaceKind::Rubble:
      return "rubble";
    case SurfaceKind::Regolith:
      return "regolith";
    case SurfaceKind::CraterRim:
      return "crater_rim";
  }
  return "unknown";
}

}  // namespace pcl_terrain::sim
