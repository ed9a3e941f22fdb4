#include <pcl_terrain/options/mount_options.h>

#include <pcl_terrain/common/angles.h>

#include <CLI/CLI.hpp>

#include <stdexcept>

namespace pcl_terrain::options {

void addMountOptions(CLI::App& app, MountOptions& o) {
  app.add_option("--sensor-height", o.height_m, "Sensor height above the robot's floor [m]")
      ->capture_default_str();
  app.add_option("--sensor-forward", o.forward_m, "Sensor ahead of the robot's reference point [m]")
      ->capture_default_str();
  app.add_option("--sensor-pitch", o.pitch_deg, "Sensor pitch, positive looking down [deg]")
      ->capture_default_str();
  app.add_option("--sensor-roll", o.roll_deg, "Sensor roll, positive left side up (REP-103) [deg]")
      ->capture_default_str();
  app.add_option("--sensor-yaw", o.yaw_deg, "Sensor yaw, positive looking left [deg]")
      ->capture_default_str();
  app.add_option("--input-frame", o.input_frame,
                 "Frame of the input clouds: sensor (as the sensor delivers them; the mount levels "
                 "them) or robot "
                 "(already levelled, the robot's floor at z = 0; the mount then only says where "
                 "the sensor is)")
      ->check(CLI::IsMember({"sensor", "robot"}))
      ->capture_default_str();
}

SensorMount MountOptions::toMount() const {
  SensorMount m;
  m.height = height_m;
  m.forward = forward_m;
  m.pitch = deg2rad(pitch_deg);
  m.roll = deg2rad(roll_deg);
  m.yaw = deg2rad(yaw_deg);
  try {
    m.validate();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("--sensor-*: ") + e.what());
  }
  return m;
}

}  // namespace pcl_terrain::options
