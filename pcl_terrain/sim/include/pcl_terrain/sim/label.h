#pragma once
/// \file label.h
/// \brief Layout of the per-point ground-truth label written into pcl::PointXYZL::label.
///
/// \code
///  bit  31 ........ 27 | 26        | 25     | 24       | 23 ..... 16  | 15 ............ 0
///        reserved (0)  | corrupted | mixed  | drivable | SurfaceKind  | instance (primitive index
///        + 1)
/// \endcode
/// - instance: index of the scene primitive the ray hit, plus one; 0 for no hit, mixed or corrupted
/// pixels.
/// - SurfaceKind: what the primitive is (ground, ramp, wall, vegetation, ...), see the enum below.
/// - drivable: the surface is drivable for the RobotLimits of the simulation (incline and step).
/// - mixed: a ToF "flying pixel" at a depth edge, its range blends two surfaces (lies on neither).
/// - corrupted: the pixel was replaced by the bright-sunlight failure of the ToF sensor.
/// NaN points (no return) carry label 0.

#include <pcl_terrain/common/enum_names.h>

#include <cstdint>
#include <string>

namespace pcl_terrain::sim {

/// \brief What a primitive represents; stored in bits 16..23 of the label.
enum class SurfaceKind : std::uint8_t {
  None = 0,        ///< no hit
  Ground = 1,      ///< the ground plane (floor, concrete, meadow)
  Ramp = 2,        ///< inclined drivable slab (wooden/stone/concrete ramp, hill)
  Platform = 3,    ///< raised or lowered flat slab (curb, plateau, the robot's own platform)
  Wall = 4,        ///< wall or large vertical structure
  Box = 5,         ///< box or barrel obstacle
  Vegetation = 6,  ///< volumetric scatter: bush, tree canopy
  Trunk = 7,       ///< tree trunk
  Rock = 8,        ///< rock (planetary or rubble)
  Post = 9,        ///< stepfield post
  Cloth = 10,      ///< hanging cloth
  Vehicle = 11,    ///< car body or wheel
  Railing = 12,    ///< railing bar or post
  Rubble = 13,     ///< debris pieces on the ground
  Regolith = 14,   ///< planetary ground surface
  CraterRim = 15,  ///< sloped crater rim segment
};

/// \brief The lower-case surface names of label sidecars and manifests.
constexpr auto enumNameTable(SurfaceKind) {
  return makeEnumNames<SurfaceKind>(
      "surface kind", "unknown",
      {"none", "ground", "ramp", "platform", "wall", "box", "vegetation", "trunk", "rock", "post",
       "cloth", "vehicle", "railing", "rubble", "regolith", "crater_rim"});
}

constexpr std::uint32_t kInstanceMask = 0xFFFFu;          ///< \brief bits 0..15
constexpr std::uint32_t kKindShift = 16;                  ///< \brief SurfaceKind starts at bit 16
constexpr std::uint32_t kKindMask = 0xFFu << kKindShift;  ///< \brief bits 16..23
constexpr std::uint32_t kDrivableBit = 1u << 24;          ///< \brief surface drivable for the robot
constexpr std::uint32_t kMixedBit = 1u << 25;             ///< \brief ToF mixed (flying) pixel
constexpr std::uint32_t kCorruptedBit = 1u << 26;         ///< \brief sunlight-corrupted pixel

/// \brief Packs a label; instance is the primitive index + 1 (0 = none), truncated to 16 bits.
constexpr std::uint32_t makeLabel(std::uint32_t instance, SurfaceKind kind, bool drivable) {
  return (instance & kInstanceMask) | (static_cast<std::uint32_t>(kind) << kKindShift) |
         (drivable ? kDrivableBit : 0u);
}
/// \brief Primitive index + 1 of a label (0 = none).
constexpr std::uint32_t labelInstance(std::uint32_t label) {
  return label & kInstanceMask;
}
/// \brief Surface kind of a label.
constexpr SurfaceKind labelKind(std::uint32_t label) {
  return static_cast<SurfaceKind>((label & kKindMask) >> kKindShift);
}
/// \brief Whether the labelled surface is drivable.
constexpr bool labelDrivable(std::uint32_t label) {
  return (label & kDrivableBit) != 0;
}
/// \brief Whether the point is a mixed pixel.
constexpr bool labelMixed(std::uint32_t label) {
  return (label & kMixedBit) != 0;
}
/// \brief Whether the point was corrupted by sunlight.
constexpr bool labelCorrupted(std::uint32_t label) {
  return (label & kCorruptedBit) != 0;
}

}  // namespace pcl_terrain::sim
