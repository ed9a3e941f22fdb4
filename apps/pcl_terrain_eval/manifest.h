#pragma once
// Ground truth of a simulated dataset (pcl_terrain_simulate --dataset manifest.jsonl) and the
// predictions made for each snapshot.
#include <pcl_terrain/common/status.h>
#include <pcl_terrain/common/sensor_mount.h>
#include <pcl_terrain/common/terrain_class.h>
#include <pcl_terrain/sim/manifest_record.h>

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace pcl_terrain::apps {

/// One snapshot's truth: its manifest line (the simulator's one record, sim/manifest_record.h) and
/// where its cloud is.
struct Truth : sim::ManifestEntry {
  std::string path;  // file resolved against the manifest's directory
};

/// The snapshot's sensor mount.
inline const SensorMount& truthMount(const Truth& truth) {
  return truth.mount;
}

/// What one method said about one snapshot.
struct Prediction {
  std::optional<Status> status;  // how the method went; none: it gave nothing (missing)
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
  /// \brief --corridor-fallback judged the whole view (too few corridor points) [flag]
  bool whole_view = false;
  std::string error;
  bool ok() const { return status == Status::Ok; }
  /// The status as the CSV writes it: ok, insufficient_data, error or missing.
  std::string statusName() const { return status ? toString(*status) : "missing"; }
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
