#pragma once
// A dataset spec (pcl_terrain_simulate --dataset spec.json), parsed and checked before anything
// runs.
#include <pcl_terrain/common/sensor_mount.h>
#include <pcl_terrain/sim/random.h>

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace pcl_terrain::apps {

/// One scene of a dataset: its kind, tag, snapshot count (after --scale) and parameters (values or
/// [min, max] ranges drawn per snapshot).
struct SceneEntry {
  std::string scene, tag;
  std::size_t count = 0;
  nlohmann::json params = nlohmann::json::object();
};

/// One dataset: its folder name under -o, sensor, mount, sunlight and scenes.
struct DatasetEntry {
  std::string name, sensor, description;
  SensorMount mount;
  double sun_probability = 0.0, sun_min = 0.0, sun_max = 0.0;
  std::vector<SceneEntry> scenes;
};

/// Parses and validates a whole spec (scales every count by scale, reads the spec's seed); throws
/// std::invalid_argument naming the item ("spec: dataset 'x' scenes[2]: ...").
std::vector<DatasetEntry> parseDatasetSpec(const nlohmann::json& spec, double scale,
                                           std::uint64_t& seed);

/// A parameter value for one snapshot: a number or string as it is, a [min, max] range drawn from
/// rng.
std::string drawParam(const std::string& where, const nlohmann::json& value, sim::Rng& rng);

}  // namespace pcl_terrain::apps
