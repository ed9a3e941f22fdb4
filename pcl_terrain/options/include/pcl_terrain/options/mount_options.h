#pragma once
/// \file mount_options.h
/// \brief The sensor mount as every tool takes it: --sensor-height, --sensor-forward,
/// --sensor-pitch,
/// --sensor-roll, --sensor-yaw, with SensorMount's own defaults.

#include <pcl_terrain/options/cli_fwd.h>
#include <pcl_terrain/common/sensor_mount.h>

#include <string>

namespace pcl_terrain::options {

/// \brief The mount as typed: metres and degrees.
struct MountOptions {
  double height_m = SensorMount().height;    ///< \brief --sensor-height [m]
  double forward_m = SensorMount().forward;  ///< \brief --sensor-forward [m]
  double pitch_deg = 0.0;                    ///< \brief --sensor-pitch, positive looking down [deg]
  double roll_deg = 0.0;                     ///< \brief --sensor-roll [deg]
  double yaw_deg = 0.0;                      ///< \brief --sensor-yaw, positive looking left [deg]
  std::string input_frame = "sensor";        ///< \brief --input-frame: sensor or robot
  /// \brief The mount in the library's units; throws std::invalid_argument naming the option.
  SensorMount toMount() const;
  /// \brief The frame the input clouds are in.
  CloudFrame frame() const {
    return input_frame == "robot" ? CloudFrame::Robot : CloudFrame::Sensor;
  }
};

/// \brief Registers the five mount options and --input-frame on app, bound to options, defaults
/// shown.
void addMountOptions(CLI::App& app, MountOptions& options);

}  // namespace pcl_terrain::options
