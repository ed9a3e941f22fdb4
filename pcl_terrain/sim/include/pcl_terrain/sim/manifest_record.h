#pragma once
/// \file manifest_record.h
/// \brief One line of a simulated dataset's manifest (DIR/manifest.jsonl): written by
/// pcl_terrain_simulate, read by pcl_terrain_eval. Defined once, here, for both.
///
/// Keys: file (the snapshot, relative to the manifest's folder or absolute), dataset, scene, tag,
/// sensor, valid, class (a TerrainClass name; "none" when not valid), passable, frame ("robot" or
/// "sensor"), sensor_height_m, sensor_forward_m [m], pitch_deg, roll_deg, yaw_deg [deg] (the
/// mount, common/sensor_mount.h signs), points, seed, sunlight. docs/SIMULATION_EVAL.md.

#include <pcl_terrain/common/sensor_mount.h>
#include <pcl_terrain/common/terrain_class.h>

#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <string>

namespace pcl_terrain::sim {

/// \brief One snapshot as its manifest line describes it.
struct ManifestEntry {
  std::string file;     ///< \brief the snapshot's cloud, relative to the manifest or absolute
  std::string dataset;  ///< \brief the dataset spec's name ("" when not from a spec)
  std::string scene;    ///< \brief the scene it was rendered from
  std::string tag;      ///< \brief the row it is counted in (default: the scene)
  std::string sensor;   ///< \brief the sensor model's name
  bool valid = true;    ///< \brief the simulator saw enough of the terrain to label it
  /// \brief the true class (meaningful when valid)
  TerrainClass terrain_class = TerrainClass::Obstacle;
  bool passable = false;    ///< \brief the true passability
  bool robot_frame = true;  ///< \brief the cloud is in the robot frame, else the sensor frame
  SensorMount mount;        ///< \brief where the sensor was [m, rad]
  std::size_t points = 0;   ///< \brief finite points in the snapshot [count]
  std::uint64_t seed = 0;   ///< \brief the snapshot's noise seed
  double sunlight = 0.0;    ///< \brief ToF bright-sunlight corruption [0, 1]
};

/// \brief The manifest line of an entry.
nlohmann::json toManifestLine(const ManifestEntry& entry);

/// \brief An entry from a manifest line. file, class and passable are required; the others take
/// the defaults above (tag: the scene; the mount: SensorMount's). Throws std::invalid_argument
/// naming the key and the value as written for a missing or mistyped field, an unknown class of a
/// valid entry, a frame other than robot or sensor, or a mount the classifier would refuse.
ManifestEntry manifestEntryFromJson(const nlohmann::json& line);

}  // namespace pcl_terrain::sim
