#pragma once
// Ground truth of a simulated dataset (pcl_terrain_simulate --dataset manifest.jsonl) and the
// predictions made for each snapshot.
#include <pcl_terrain/common/sensor_mount.h>
#include <pcl_terrain/common/terrain_class.h>

#include <map>
#include <string>
#include <vector>

namespace pcl_terrain::apps {

/// One snapshot's truth, as the manifest line gives it.
struct Truth {
  std::string path;  // resolved against the manifest's directory
  std::string file;  // as written in the manifest
  std::string dataset, scene, tag, sensor;
  bool valid = false;  // the simulator saw enough to label it
  TerrainClass terrain_class = TerrainClass::Obstacle;
  bool passable = false;
  double sensor_height = 0.5;   // [m]
  double sensor_forward = 0.0;  // [m]
  double pitch_deg = 0.0, roll_deg = 0.0, yaw_deg = 0.0;
  bool robot_frame = true;
};

/// The snapshot's sensor mount (height, forward offset, pitch, roll and yaw from the manifest).
SensorMount truthMount(const Truth& truth);

/// What one method said about one snapshot.
struct Prediction {
  std::string status = "missing";  // ok, insufficient_data, error, missing
  TerrainClass terrain_class = TerrainClass::Obstacle;
  bool passable = false;
  double time_ms = 0.0;
  std::size_t points = 0;
  // Hough only (0 otherwise), for reading failures in the CSV: the floor bin's and bin_max's share
  // of the points, bins above t_m, the refined plane, the obstacle check's share and verdict.
  double floor_share = 0.0, max_share = 0.0;
  std::size_t peak_bins = 0;
  double inclination_deg = 0.0, step_m = 0.0, off_plane_share = 0.0;
  bool by_check = false;
  std::string error;
  bool ok() const { return status == "ok"; }
};

/// A snapshot with the predictions of every method run on it ("hough@45", "ransac", "given", ...).
struct Record {
  Truth truth;
  std::map<std::string, Prediction> predictions;
};

/// A failed input: what (a file, or "file:LINE") and why.
struct InputError {
  std::string file, reason;
};

/// Reads manifest lines; appends {"manifest:LINE", reason} to errors for lines that do not parse.
std::vector<Record> readManifest(const std::string& path, std::vector<InputError>& errors);

/// Reads `pcl_terrain_classify --json` lines into records[*].predictions["given"], matching by file
/// path (as given, or by the manifest's relative path as a suffix); errors name bad lines and
/// snapshots without a result.
void readClassifierResults(const std::string& path, std::vector<Record>& records,
                           std::vector<InputError>& errors);

}  // namespace pcl_terrain::apps
