#pragma once
// --dem FILE: snapshots of a rover at random poses over a DEM, with the truth of docs/DEM.md.
#include <pcl_terrain/apps/tool_shell.h>
#include <pcl_terrain/common/angles.h>
#include <pcl_terrain/common/sensor_mount.h>
#include <pcl_terrain/sim/dem_truth.h>

#include <cstdint>
#include <limits>
#include <string>

namespace pcl_terrain::apps {

/// Options of a DEM run; the defaults are seed 001's planetary setting.
struct DemOptions {
  std::string dem_path;
  double npy_resolution = 0.0;  // [m], .npy only
  std::size_t snapshots = 36;   // seed 001: 3 terrains x 12
  std::uint64_t seed = 1;
  std::string out_dir;
  std::string sensor = "usarsim_tof";  // the seed's ToF model
  SensorMount mount = seedMount();     // before the body's attitude on the DEM is added
  bool robot_frame = true;
  double sunlight = 0.0;  // ToF bright-sunlight corruption [0, 1]
  sim::DemRobot robot;
  /// \brief --pose-x-range: lowest world x of a drawn pose (a spatial split; default none) [m]
  double pose_x_min = -std::numeric_limits<double>::infinity();
  /// \brief upper end of --pose-x-range [m]
  double pose_x_max = std::numeric_limits<double>::infinity();
  /// The planetary mount of samples/datasets/planetary.json: 0.45 m up, 2 deg down.
  static SensorMount seedMount() {
    SensorMount m;
    m.height = 0.45;
    m.pitch = deg2rad(2.0);
    return m;
  }
};

/// Loads the DEM (false with "FILE: reason" for a bad one; nothing is written then), draws the
/// poses (redrawn where placeRobot() or demTruth() is not valid, or the sensor sees < 50 points),
/// renders and writes out_dir/dem/dem_NNNNN_<kind>.pcd with sidecars and out_dir/manifest.jsonl.
/// Throws std::invalid_argument for impossible options, std::runtime_error when no valid pose is
/// found or a file cannot be written.
bool runDemDataset(const DemOptions& options, const ToolShell& shell, std::string& error);

}  // namespace pcl_terrain::apps
