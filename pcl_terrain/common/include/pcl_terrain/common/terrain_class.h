#pragma once
/// \file terrain_class.h
/// \brief The five terrain classes of the Hough classifier.

#include <pcl_terrain/common/enum_names.h>
#include <pcl_terrain/common/status.h>

#include <optional>
#include <string>

namespace pcl_terrain {

/// \brief Terrain type in front of the robot (seed 000, section 2.3.1).
enum class TerrainClass {
  Floor,    ///< flat horizontal ground at the robot's own level
  Ramp,     ///< inclined ground: driving onto it changes only the robot's pitch/roll passively
  Plateau,  ///< flat horizontal ground above the robot's level (a step up)
  Canyon,   ///< flat horizontal ground below the robot's level (a step down)
  Obstacle  ///< no single dominant plane: not drivable
};

/// \brief The lower-case class names of labels, JSON records and confusion matrices.
constexpr auto enumNameTable(TerrainClass) {
  return makeEnumNames<TerrainClass>("terrain class", "obstacle",
                                     {"floor", "ramp", "plateau", "canyon", "obstacle"});
}

/// \brief Number of terrain classes (for confusion matrices).
constexpr int kNumTerrainClasses = 5;

}  // namespace pcl_terrain
