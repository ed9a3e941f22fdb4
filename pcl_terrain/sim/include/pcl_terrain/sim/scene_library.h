#pragma once
/// \file scene_library.h
/// \brief The named scene kinds (seed 000 Tables 5/6, the stepfield, seed 001's planetary terrain).

#include <pcl_terrain/sim/scene.h>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace pcl_terrain::sim {

/// \brief One settable parameter of a scene kind.
struct SceneParam {
  std::string name;         ///< \brief key for --param name=value
  double default_value;     ///< \brief value when not given
  double min_value;         ///< \brief smallest allowed
  double max_value;         ///< \brief largest allowed
  std::string description;  ///< \brief meaning and unit
  /// \brief non-empty: a comma-separated list parameter with this default
  std::string default_list = {};
};

/// \brief A scene kind: name, description, parameters.
struct SceneKind {
  std::string name;                ///< \brief e.g. "ramp"
  std::string description;         ///< \brief one line
  std::vector<SceneParam> params;  ///< \brief settable parameters
};

/// \brief Every scene kind, in a stable order.
const std::vector<SceneKind>& sceneKinds();

/// \brief Builds scene `name` with parameters (missing ones take defaults; lists such as
/// "levels" are comma-separated). Random parts (rubble, rocks, posts) are drawn from `seed`.
/// Throws std::invalid_argument naming the unknown scene, unknown parameter or value out of range.
Scene makeScene(const std::string& name, const std::map<std::string, std::string>& params,
                std::uint64_t seed);

}  // namespace pcl_terrain::sim
